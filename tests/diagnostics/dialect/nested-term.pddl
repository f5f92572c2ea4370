; The paper nests arguments in lists, (free (manip)), (on (?s ?t)): arguments are ?variables or
; object names. The fix-it drops the inner parentheses of ?variables and constants; no arity
; error follows.
(define (domain paper)
  (:requirements :strips :typing :negative-preconditions :motion-descriptors)
  (:types graspable surface manipulator pot - object sponge ladle - graspable table - surface)
  (:constants jaco - manipulator)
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
    :effect (not (clean ?m)) :motion (and (rotate-around ?p frame) (direction-of ?l axis)))
  ; A bare name that is no constant names a parameter by its type, as Listing 1's (free (manip))
  ; does: the fix-it writes that parameter, not an undeclared constant.
  ; expect: note@+1:36 {{'manip' is no constant of the domain; it names the parameter ?m}}
  (:action release :parameters (?s ?m)
    :precondition (and (bound ?s ?m) (sponge ?s) (manipulator ?m))
    ; expect: error[MD0502]@+1 {{'(manip)' is a list, but arguments are ?variables or object names; write '?m'}}
    :effect (and (free (manip)) (not (bound ?s ?m))))
  ; A declared constant keeps its name; a name that is neither gets no fix-it.
  (:action hand-over :parameters (?s ?m) :precondition (and (bound ?s ?m) (sponge ?s))
    ; expect: error[MD0502]@+3 {{'(jaco)' is a list, but arguments are ?variables or object names; write 'jaco'}}
    ; expect: error[MD0502]@+2 {{'(arm)' is a list, but arguments are ?variables or object names}}
    ; expect: note@+1 {{'arm' is neither a constant of the domain nor a parameter}}
    :effect (and (bound ?s (jaco)) (free (arm)) (not (bound ?s ?m)))))
