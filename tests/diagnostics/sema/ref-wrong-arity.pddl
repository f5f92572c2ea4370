; A predicate used with the wrong number of arguments; the note points at its declaration.
(define (domain d)
  (:requirements :strips :typing :negative-preconditions)
  (:types cup table)
  ; expect: note@+2 {{'on' is declared here with 2 parameters}}
  ; expect: note@+1 {{'on' is declared here with 2 parameters}}
  (:predicates (on ?c - cup ?t - table))
  (:action put :parameters (?c - cup ?t - table)
    ; expect: error[MD0204]@+1 {{predicate 'on' takes 2 arguments, but 1 is given}}
    :precondition (not (on ?c))
    ; expect: error[MD0204]@+1 {{predicate 'on' takes 2 arguments, but 3 are given}}
    :effect (on ?c ?t ?t)))
