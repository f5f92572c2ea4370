; A ')' missing inside (:predicates ...): the next entry begins at the same column, so the
; list before it was over; the predicates declared after it still exist.
; verify-options: no-unused
(define (domain d)
  (:requirements :strips)
  ; expect: error[MD0001]@+2 {{missing ')'}}
  ; expect: note@+1:16 {{this '(' is not closed}}
  (:predicates (p ?x
               (q ?x))
  ; expect: note@-2 {{line 9 begins outside it}}

  (:action a
    :parameters (?x)
    :precondition (p ?x)
    :effect (q ?x)))
