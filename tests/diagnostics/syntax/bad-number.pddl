; A number too large for a double is no number.
(define (domain d)
  (:requirements :strips :numeric-fluents)
  (:predicates (p))
  (:functions (f))
  ; expect: error[MD0013]@+1:50 {{'1e999' is not a valid number}}
  (:action a :parameters () :precondition (> (f) 1e999) :effect (p)))
