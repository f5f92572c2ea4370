; Variables that are not parameters, as the paper writes them: '?_m' (meant as "any
; manipulator") in a precondition and '?frame' where the attribute belongs (Listing 4). The
; notes name the parameters that exist; for '?frame' the fix-it writes the attribute 'frame'.
(define (domain paper)
  (:requirements :strips :typing :negative-preconditions :motion-descriptors)
  (:types graspable surface manipulator pot - object sponge ladle - graspable table - surface)
  (:predicates (free ?m) (bound ?o ?m) (on ?o ?s) (clean ?t)
               (sponge ?x) (table ?x) (manipulator ?x) (pot ?x) (ladle ?x))
  (:attributes (axis ?o - graspable) - line (roi ?s - surface) - plane (frame ?p - pot) - frame)
  ; expect: note@+1 {{parameters of 'pick' are ?s ?t ?m}}
  (:action pick :parameters (?s ?t ?m)
    :precondition (and (free ?m) (sponge ?s) (table ?t) (manipulator ?m) (on ?s ?t)
                       ; expect: error[MD0203]@+2 {{'?_m' is not a parameter of action 'pick'}}
                       ; expect: note@+1 {{PDDL has no wildcard variables}}
                       (not (bound ?s ?_m)))
    :effect (and (bound ?s ?m) (not (free ?m)) (not (on ?s ?t)))
    :motion (and (direction-of ?s axis) (perpendicular-to ?s axis)))
  (:action stir :parameters (?l ?p ?m)
    :precondition (and (bound ?l ?m) (pot ?p) (manipulator ?m) (ladle ?l) (clean ?p))
    :effect (not (clean ?p))
    ; expect: error[MD0304]@+3 {{'?frame' is not a parameter of action 'stir'}}
    ; expect: note@+2 {{parameters of 'stir' are ?l ?p ?m; rotate-around takes an object and one of its attributes}}
    ; expect: note@+1 {{did you mean the attribute 'frame' of ?p?}}
    :motion (rotate-around ?p ?frame))
  (:action wipe :parameters (?s ?t ?m) :precondition (and (sponge ?s) (table ?t) (bound ?s ?m))
    :effect (clean ?t) :motion (and (parallel-to ?t roi) (direction-of ?t roi))))
