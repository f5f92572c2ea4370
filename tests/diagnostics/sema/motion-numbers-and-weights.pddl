; angle-between takes its angle in degrees (0 to 180) as a number; a number is no attribute;
; a (* WEIGHT call) needs a positive weight.
(define (domain k)
  (:requirements :strips :typing :motion-descriptors)
  (:types graspable surface manipulator - object sponge cup - graspable table - surface)
  (:predicates (free ?m - manipulator) (on ?o - graspable ?s - surface))
  (:attributes (axis ?o - graspable) - line (roi ?s - surface) - plane
               (top ?c - cup) - point (pouring-frame ?c - cup) - frame)
  (:action use-all :parameters (?c - cup ?t - table ?m - manipulator)
    :precondition (and (free ?m) (on ?c ?t)) :effect (not (on ?c ?t))
    :motion (and (direction-of ?c axis) (direction-of ?t roi) (reachable ?c top)
                 (direction-of ?c pouring-frame)))
  (:action tip :parameters (?c - cup ?m - manipulator) :precondition (free ?m)
    :effect (not (free ?m))
    ; expect: error[MD0309]@+2 {{the third argument of 'angle-between' is DEG (a number), not 'top'}}
    ; expect: note@+1 {{a call is written (angle-between ?object attribute DEG)}}
    :motion (and (angle-between ?c axis top) (angle-between ?c axis 45)
                 ; expect: error[MD0309]@+1 {{the angle of 'angle-between' must lie between 0 and 180 degrees, not 270}}
                 (angle-between ?c axis 270)
                 ; expect: error[MD0309]@+2 {{the second argument of 'direction-of' must be an attribute name, not a number}}
                 ; expect: note@+1 {{a call is written (direction-of ?object attribute)}}
                 (direction-of ?c 3)
                 ; expect: error[MD0310]@+1 {{the weight of a call must be a positive number, not 0}}
                 (* 0 (direction-of ?c top)) (* 2.5 (direction-of ?c pouring-frame)))))
