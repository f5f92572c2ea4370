; A parameter named twice in an action is an error: the action could not tell them apart.
; In a predicate declaration the names only document (IPC logistics writes (in ?obj ?obj)):
; a warning.
(define (domain d)
  (:requirements :strips :typing)
  (:types cup)
  ; expect: note@+2 {{first declared here}}
  ; expect: warning[MD0407]@+1 {{parameter '?c' is declared twice in predicate 'near'}}
  (:predicates (full ?c - cup) (near ?c ?c - cup))
  ; expect: note@+2 {{first declared here}}
  ; expect: error[MD0108]@+1 {{parameter '?c' is declared twice in action 'fill'}}
  (:action fill :parameters (?c ?c - cup) :precondition (near ?c ?c) :effect (full ?c)))
