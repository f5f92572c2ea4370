; A parameter written without its '?' (the fix-it adds it; the parameter is still read as ?x).
(define (domain d)
  (:requirements :strips)
  (:predicates (p ?x))
  ; expect: error[MD0015]@+1:27 {{expected a ?variable in the parameters, got 'x'}}
  (:action a :parameters (x) :precondition (p ?x) :effect (not (p ?x))))
