; One ')' too many closes the action before its :effect: the line starting with :effect says
; the action goes on. One error at that ')' (with the fix-it), and the rest is read as written.
(define (domain d)
  (:requirements :strips)
  (:predicates (p) (q))

  ; expect: note@+1:3 {{it would close this '('}}
  (:action a
    :parameters ()
    ; expect: error[MD0002]@+2:22 {{extra ')'}}
    ; expect: note@+1 {{line 13 is still inside that list}}
    :precondition (p))
    :effect (and (q) (not (p))))

  (:action b
    :parameters ()
    ; expect: error[MD0200]@+1 {{undeclared predicate 'r'}}
    :precondition (r)
    :effect (not (q))))
