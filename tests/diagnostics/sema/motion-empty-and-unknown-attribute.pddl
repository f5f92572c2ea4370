; An empty :motion, and a call naming no declared attribute (did-you-mean among the object's).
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
  (:action idle :parameters (?m - manipulator) :precondition (free ?m) :effect (not (free ?m))
    ; expect: error[MD0307]@+2 {{:motion of action 'idle' holds no descriptor call}}
    ; expect: note@+1 {{or leave :motion out}}
    :motion ())
  (:action lift :parameters (?c - cup ?m - manipulator) :precondition (free ?m)
    :effect (not (free ?m))
    ; expect: error[MD0308]@+2 {{unknown attribute 'axsi'; did you mean 'axis'?}}
    ; expect: note@+1 {{?c (cup) has axis (line), top (point), pouring-frame (frame)}}
    :motion (perpendicular-to ?c axsi)))
