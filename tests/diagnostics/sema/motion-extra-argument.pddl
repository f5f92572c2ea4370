; More arguments than the descriptor takes: the extra ones are marked.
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
  (:action pick :parameters (?c - cup ?t - table ?m - manipulator)
    :precondition (and (free ?m) (on ?c ?t)) :effect (not (on ?c ?t))
    ; expect: error[MD0302]@+2:40 {{'direction-of' takes 2 arguments: an object and one of its attributes, but 3 are given}}
    ; expect: note@+1:40 {{a call is written (direction-of ?object attribute)}}
    :motion (and (direction-of ?c axis top) (perpendicular-to ?c axis))))
