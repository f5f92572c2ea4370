; expect: note@+1:1 {{check for an extra ')' earlier}}
(define (domain d)
  (:requirements :strips)
  (:predicates (p))
  (:action a :parameters () :precondition (p) :effect (not (p))))
; expect: error[MD0012]@+1:1 {{text after the end of the definition}}
(extra)
