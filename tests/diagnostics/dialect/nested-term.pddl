; The paper nests arguments in lists, (free (manip)), (on (?s ?t)): arguments are ?variables or
; object names. The fix-it drops the inner parentheses; no arity error follows.
(define (domain paper)
  (:requirements :strips :typing :negative-preconditions :motion-descriptors)
  (:types graspable surface manipulator pot - object sponge ladle - graspable table - surface)
  (:predicates (free ?m) (bound ?o ?m) (on ?o ?s) (clean ?t)
               (sponge ?x) (table ?x) (manipulator ?x) (pot ?x) (ladle ?x))
  (:attributes (axis ?o - graspable) - line (roi ?s - surface) - plane (frame ?p - pot) - frame)
  (:action place :parameters (?s ?t ?m)
    :precondition (and (bound ?s ?m) (sponge ?s) (table ?t) (manipulator ?m))
    ; expect: error[MD0502]@+2 {{'(?s ?t)' is a list, but arguments are ?variables or object names; write '?s ?t'}}
    ; expect: error[MD0502]@+1 {{'(?m)' is a list, but arguments are ?variables or object names; write '?m'}}
    :effect (and (on (?s ?t)) (free (?m)) (not (bound ?s ?m)))
    :motion (and (perpendicular-to ?t roi) (direction-of ?t roi)))
  (:action use :parameters (?p ?l ?m) :precondition (and (pot ?p) (ladle ?l) (clean ?m))
    :effect (not (clean ?m)) :motion (and (rotate-around ?p frame) (direction-of ?l axis))))
