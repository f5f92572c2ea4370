; A word after the domain name has no place there.
; expect: error[MD0003]@+1:19 {{unexpected 'extra' after the domain name}}
(define (domain d extra)
  (:requirements :strips)
  (:predicates (p))
  (:action a :parameters () :precondition (p) :effect (not (p))))
