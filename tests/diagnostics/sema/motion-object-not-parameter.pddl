; The first argument of a call is a parameter of the action: not an object name, not a
; variable the action does not have.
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
  ; expect: note@+2 {{parameters of 'pick' are ?c ?t ?m}}
  ; expect: note@+1 {{parameters of 'pick' are ?c ?t ?m}}
  (:action pick :parameters (?c - cup ?t - table ?m - manipulator)
    :precondition (and (free ?m) (on ?c ?t)) :effect (not (on ?c ?t))
    ; expect: error[MD0303]@+2 {{the first argument of 'direction-of' must be a parameter of action 'pick', not 'cup1'}}
    ; expect: note@+1 {{a call is written (direction-of ?object attribute)}}
    :motion (and (direction-of cup1 axis)
                 ; expect: error[MD0203]@+1 {{'?cup' is not a parameter of action 'pick'}}
                 (perpendicular-to ?cup axis))))
