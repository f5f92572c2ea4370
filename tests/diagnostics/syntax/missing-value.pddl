; An action keyword directly followed by the next keyword.
(define (domain d)
  (:requirements :strips)
  (:predicates (p))
  ; expect: error[MD0018]@+1:29 {{':precondition' has no value}}
  (:action a :parameters () :precondition :effect (p)))
