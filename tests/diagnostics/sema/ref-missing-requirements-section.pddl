; Without any (:requirements ...) PDDL assumes :strips. The first missing flag's fix-it adds
; the whole section with every flag the domain needs, so that --fix adds it once.
(define (domain d)
  (:types cup)
  (:predicates (full ?c - cup))
  ; expect: warning[MD0206]@-2 {{typed names ('- TYPE', :types) used without the requirement ':typing'}}
  ; expect: note@-3 {{the domain has no (:requirements ...); add (:requirements :strips :typing :negative-preconditions)}}
  (:action fill :parameters (?c - cup)
    ; expect: warning[MD0206]@+2 {{':negative-preconditions'}}
    ; expect: note@+1 {{add ':negative-preconditions' to the domain's (:requirements ...)}}
    :precondition (not (full ?c))
    :effect (full ?c)))
