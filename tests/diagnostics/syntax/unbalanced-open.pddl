; The input ends with (define ...) still open: the ')' belongs after the last section, where
; the error is; the '(' it closes is labelled.
; verify-options: no-unused
; expect: note@+3:1 {{this '(' is not closed}}
; expect: error[MD0001]@+4 {{missing ')'}}
; expect: note@+3 {{the input ends with it still open}}
(define (domain d)
  (:requirements :strips)
  (:predicates (p))
