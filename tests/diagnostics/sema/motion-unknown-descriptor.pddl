; A descriptor that is not in the registry: did-you-mean, and the note lists them all.
(define (domain k)
  (:requirements :strips :typing :motion-descriptors)
  (:types graspable surface manipulator - object sponge cup - graspable table - surface)
  (:predicates (free ?m - manipulator) (on ?o - graspable ?s - surface))
  (:attributes (axis ?o - graspable) - line (roi ?s - surface) - plane
               (top ?c - cup) - point (pouring-frame ?c - cup) - frame)
  (:action stir :parameters (?c - cup ?m - manipulator) :precondition (free ?m)
    :effect (not (free ?m))
    ; expect: error[MD0300]@+2 {{unknown motion descriptor 'rotate_around'; did you mean 'rotate-around'?}}
    ; expect: note@+1 {{the descriptors are parallel-to, perpendicular-to, direction-of, opposite-to, angle-between, rotate-around, tilt, reachable}}
    :motion (and (rotate_around ?c pouring-frame) (direction-of ?c top)))
  (:action wipe :parameters (?t - table ?s - sponge ?m - manipulator)
    :precondition (and (free ?m) (on ?s ?t)) :effect (not (on ?s ?t))
    :motion (and (parallel-to ?t roi) (perpendicular-to ?s axis))))
