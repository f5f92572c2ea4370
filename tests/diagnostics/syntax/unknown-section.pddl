; An unknown section keyword is reported with a did-you-mean; the rest still parses.
; verify-options: no-hygiene
(define (domain d)
  (:requirements :strips)
  ; expect: error[MD0007]@+1:4 {{':predicats'}}
  (:predicats (p))
  (:action a :parameters () :precondition (and) :effect (and)))
