; A '-' at the end of a typed list.
(define (domain d)
  (:requirements :strips)
  (:predicates (p ?x))
  ; expect: error[MD0014]@+1:30 {{'-' must be followed by a type in the parameters}}
  (:action a :parameters (?x -) :precondition (p ?x) :effect (not (p ?x))))
