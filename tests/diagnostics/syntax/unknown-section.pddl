; An unknown section keyword is reported with a did-you-mean, and the section is read as the
; one it was meant to be: its declarations exist, so their uses are not errors too (one
; diagnostic for the one mistake). A keyword of the other file kind is not guessed at.
; verify-options: no-hygiene
(define (domain d)
  (:requirements :strips :negative-preconditions)
  ; expect: error[MD0007]@+1:4 {{unknown domain section ':predicats'; did you mean ':predicates'?}}
  (:predicats (p) (q))
  ; expect: error[MD0007]@+2:4 {{unknown domain section ':init'}}
  ; expect: note@+1 {{belongs in a problem file}}
  (:init (p))
  ; expect: error[MD0007]@+1:29 {{unknown action keyword ':precondtion'; did you mean ':precondition'?}}
  (:action a :parameters () :precondtion (and (p) (not (q))) :effect (q))
  ; expect: error[MD0007]@+1:47 {{unknown action keyword ':efect'; did you mean ':effect'?}}
  (:action b :parameters () :precondition (q) :efect (not (q))))
