; The paper lists effects and descriptor calls without 'and': ((a) (b)). The fix-it inserts it.
(define (domain paper)
  (:requirements :strips :typing :negative-preconditions :motion-descriptors)
  (:types graspable surface manipulator pot - object sponge ladle - graspable table - surface)
  (:predicates (free ?m) (bound ?o ?m) (on ?o ?s) (clean ?t)
               (sponge ?x) (table ?x) (manipulator ?x) (pot ?x) (ladle ?x))
  (:attributes (axis ?o - graspable) - line (roi ?s - surface) - plane (frame ?p - pot) - frame)
  (:action place :parameters (?s ?t ?m)
    :precondition (and (bound ?s ?m) (sponge ?s) (table ?t) (manipulator ?m))
    ; expect: error[MD0501]@+1 {{a list of formulas needs 'and': write (and (...) (...))}}
    :effect ((on ?s ?t) (free ?m) (not (bound ?s ?m)))
    ; expect: error[MD0501]@+1 {{several descriptor calls need 'and': write (and (...) (...))}}
    :motion ((perpendicular-to ?t roi) (direction-of ?t roi)))
  (:action use :parameters (?p ?l ?m) :precondition (and (pot ?p) (ladle ?l) (clean ?m))
    :effect (not (clean ?m)) :motion (and (rotate-around ?p frame) (direction-of ?l axis))))
