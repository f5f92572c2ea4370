; A gate such as reachable may stand in a precondition (it is evaluated against the world's
; geometry) and is checked like the same call in :motion; cost descriptors may not.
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
  (:action pour :parameters (?c - cup ?m - manipulator)
    :precondition (and (free ?m) (reachable ?c top)
                       ; expect: error[MD0311]@+2 {{'direction-of' is a motion descriptor, not a condition: it belongs in the action's :motion}}
                       ; expect: note@+1 {{only gates such as 'reachable' may stand in a precondition}}
                       (direction-of ?c axis)
                       ; expect: error[MD0305]@+2 {{'roi' is not an attribute of ?c (cup)}}
                       ; expect: note@+1 {{?c (cup) has axis (line), top (point), pouring-frame (frame)}}
                       (reachable ?c roi))
    ; expect: note@-14 {{'roi' is declared for surface}}
    :effect (not (free ?m))))
