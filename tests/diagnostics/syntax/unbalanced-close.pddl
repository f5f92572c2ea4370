(define (domain d)
  (:requirements :strips)
  (:predicates (p))
  (:action a :parameters () :precondition (p) :effect (not (p))))
; expect: error[MD0002]@+2:1 {{no matching '('}}
; expect: note@+1 {{remove it, or add the '('}}
)
