; The domain the problem files next to it are checked against (their verify-domain). Not a
; .pddl file, so that it is not also run on its own: the notes below point into it from the
; problems' diagnostics.
; expect: note@+1 {{the domain is declared here}}
(define (domain kitchen)
  (:requirements :strips :typing :negative-preconditions)
  (:types graspable surface manipulator - object cup - graspable table - surface)
  ; expect: note@+1 {{the constant is declared here}}
  (:constants jaco - manipulator)
  ; expect: note@+4 {{'on' is declared here with 2 parameters}}
  ; expect: note@+3 {{parameter ?o of 'on' is declared here}}
  ; expect: note@+2 {{parameter ?o of 'on' is declared here}}
  ; expect: note@+1 {{parameter ?s of 'on' is declared here}}
  (:predicates (free ?m - manipulator) (on ?o - graspable ?s - surface)
               (held ?o - graspable ?m - manipulator))
  (:action pick :parameters (?o - graspable ?s - surface ?m - manipulator)
    :precondition (and (free ?m) (on ?o ?s))
    :effect (and (held ?o ?m) (not (on ?o ?s)) (not (free ?m)))))
