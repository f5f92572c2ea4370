; A keyword where a formula's head belongs.
(define (domain d)
  (:requirements :strips)
  (:predicates (p))
  ; expect: error[MD0017]@+1:44 {{':foo' cannot start a formula; is a ')' missing before it?}}
  (:action a :parameters () :precondition (:foo) :effect (not (p))))
