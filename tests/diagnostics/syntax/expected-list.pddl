; :parameters followed by a word instead of a list.
(define (domain d)
  (:requirements :strips)
  (:predicates (p))
  ; expect: error[MD0016]@+1:26 {{expected (?param - type ...) after :parameters}}
  (:action a :parameters x :precondition (p) :effect (not (p))))
