; One ')' missing at the end of an action: the next line starting with (:action says where it
; belonged. One error there (with the fix-it), and the next action is still checked: its
; undeclared predicate is reported, and nothing else.
(define (domain d)
  (:requirements :strips)
  (:predicates (p) (q))

  ; expect: note@+1:3 {{this '(' is not closed}}
  (:action a
    :parameters ()
    :precondition (p)
    ; expect: error[MD0001]@+2 {{missing ')'}}
    ; expect: note@+1 {{line 16 begins outside it}}
    :effect (and (q) (not (p)))

  (:action b
    :parameters ()
    ; expect: error[MD0200]@+1 {{undeclared predicate 'r'}}
    :precondition (r)
    :effect (not (q))))
