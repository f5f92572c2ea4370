; An attribute is available on the type it is declared for and on all its subtypes; anything
; else is an error that lists what the object does have.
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
  (:action place :parameters (?s - sponge ?t - table ?m - manipulator)
    :precondition (free ?m) :effect (on ?s ?t)
    ; sponge inherits axis from graspable: fine. roi belongs to surfaces.
    ; expect: error[MD0305]@+3 {{'roi' is not an attribute of ?s (sponge)}}
    ; expect: note@+2 {{?s (sponge) has axis (line)}}
    ; expect: note@-11 {{'roi' is declared for surface}}
    :motion (and (perpendicular-to ?s axis) (direction-of ?s roi) (direction-of ?t roi))))
