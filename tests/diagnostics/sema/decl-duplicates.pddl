; Constants, predicates, functions and actions declared twice: an error at the repeat, a note
; at the first declaration.
(define (domain d)
  (:requirements :strips :typing :numeric-fluents)
  (:types cup)
  ; expect: note@+2 {{first declared here}}
  ; expect: error[MD0103]@+1 {{constant 'c1' is declared twice}}
  (:constants c1 c1 - cup)
  ; expect: note@+2 {{first declared here with 1 parameter}}
  ; expect: error[MD0104]@+1 {{predicate 'full' is declared twice}}
  (:predicates (full ?c - cup) (full ?a ?b))
  ; expect: note@+2 {{first declared here with 0 parameters}}
  ; expect: error[MD0105]@+1 {{function 'level' is declared twice}}
  (:functions (level) (level ?c - cup))
  ; expect: note@+1 {{first declared here}}
  (:action fill :parameters (?c - cup) :precondition (< (level) 3) :effect (full ?c))
  ; expect: error[MD0107]@+1 {{action 'fill' is declared twice}}
  (:action fill :parameters (?c - cup) :precondition (< (level) 3) :effect (full ?c)))
