(define (domain d)
  (:requirements :strips :typng) ; expect: error[MD0008]@+0:26 {{:typng}}
  (:predicates (p))
  (:action a :parameters () :precondition (p) :effect (not (p))))
