; The paper writes not(p) and not (p): PDDL puts the operator inside, (not (p)). The fix-it
; adds the parentheses.
(define (domain paper)
  (:requirements :strips :typing :negative-preconditions :motion-descriptors)
  (:types graspable surface manipulator pot - object sponge ladle - graspable table - surface)
  (:predicates (free ?m) (bound ?o ?m) (on ?o ?s) (clean ?t)
               (sponge ?x) (table ?x) (manipulator ?x) (pot ?x) (ladle ?x))
  (:attributes (axis ?o - graspable) - line (roi ?s - surface) - plane (frame ?p - pot) - frame)
  (:action pick :parameters (?s ?t ?m)
    :precondition (and (free ?m) (sponge ?s) (table ?t) (manipulator ?m) (on ?s ?t)
                       ; expect: error[MD0500]@+2 {{write '(not (bound ?s ?m))' instead of 'not(bound ?s ?m)'}}
                       ; expect: note@+1 {{in PDDL every operator goes inside the parentheses}}
                       not(bound ?s ?m))
    ; expect: error[MD0500]@+2 {{write '(not (free ?m))' instead of 'not (free ?m)'}}
    ; expect: note@+1 {{in PDDL every operator goes inside the parentheses}}
    :effect (and (bound ?s ?m) not (free ?m) (not (on ?s ?t)))
    :motion (and (direction-of ?s axis) (perpendicular-to ?s axis)))
  (:action use :parameters (?p ?t ?l) :precondition (and (pot ?p) (table ?t) (ladle ?l) (clean ?t))
    :effect (not (clean ?t)) :motion (and (rotate-around ?p frame) (direction-of ?t roi))))
