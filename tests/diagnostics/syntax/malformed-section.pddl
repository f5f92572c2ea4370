; (domain) without its name.
; expect: error[MD0011]@+1:9 {{the domain needs a name: (domain NAME)}}
(define (domain)
  (:requirements :strips)
  (:predicates (p))
  (:action a :parameters () :precondition (p) :effect (not (p))))
