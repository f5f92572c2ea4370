; A ')' removed in the middle of a line: the layout says which line, not after which word.
; One error at the end of the line, no fix-it (with it the precondition would still be
; wrong), and nothing else reported in the action.
; verify-options: no-unused
(define (domain d)
  (:requirements :strips)
  (:predicates (p ?x) (q ?x))

  (:action a
    :parameters (?x)
    ; expect: error[MD0001]@+4 {{missing ')'}}
    ; expect: note@+3:19 {{this '(' is not closed}}
    ; expect: note@+2 {{line 16 begins outside it}}
    ; expect: note@+1 {{the section has other mistakes}}
    :precondition (and (p ?x (q ?x))
    :effect (not (p ?x))))
