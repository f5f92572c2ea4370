; The opener that is never closed is the error; where the input ended is a note.
; verify-options: no-unused
; expect: error[MD0001]@+1:1 {{this '(' is never closed}}
(define (domain d)
  (:requirements :strips)
  (:predicates (p)) ; expect: note@+1:1 {{input ends here}}
