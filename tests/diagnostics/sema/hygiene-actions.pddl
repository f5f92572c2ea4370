; Actions that cannot do what they say: a precondition that contradicts itself, no effect, an
; effect that adds and deletes the same atom.
(define (domain k)
  (:requirements :strips :typing :negative-preconditions)
  (:types cup)
  (:predicates (full ?c - cup) (clean ?c - cup))
  (:action fill :parameters (?c - cup)
    ; expect: note@+2:24 {{the positive literal is here}}
    ; expect: warning[MD0403]@+1:50 {{the precondition of 'fill' requires both 'full ?c' and its negation: the action can never apply}}
    :precondition (and (full ?c) (and (clean ?c) (not (full ?c))))
    :effect (clean ?c))
  ; expect: warning[MD0404]@+2 {{action 'look' has no :effect}}
  ; expect: note@+1 {{executing it cannot make progress}}
  (:action look :parameters (?c - cup) :precondition (clean ?c))
  ; expect: warning[MD0404]@+2 {{action 'wait' has an empty :effect}}
  ; expect: note@+1 {{executing it cannot make progress}}
  (:action wait :parameters (?c - cup) :precondition (full ?c) :effect (and))
  (:action rinse :parameters (?c - cup) :precondition (full ?c)
    ; expect: note@+2:18 {{added here}}
    ; expect: warning[MD0405]@+1:29 {{the effect of 'rinse' both adds and deletes 'clean ?c'; the add wins}}
    :effect (and (clean ?c) (not (clean ?c)) (not (full ?c)))))
