; A ?variable that is neither a parameter nor quantified: the note lists the parameters. The
; paper writes `?_m` for "any manipulator": PDDL has no wildcards, the note says what to write.
(define (domain d)
  (:requirements :strips :typing :negative-preconditions :existential-preconditions)
  (:types sponge manipulator)
  (:predicates (bound ?s - sponge ?m - manipulator) (free ?m - manipulator))
  ; expect: note@+2 {{parameters of 'pick' are ?s ?m}}
  ; expect: note@+1 {{parameters of 'pick' are ?s ?m}}
  (:action pick :parameters (?s - sponge ?m - manipulator)
    ; expect: error[MD0203]@+2 {{'?_m' is not a parameter of action 'pick'}}
    ; expect: note@+1 {{PDDL has no wildcard variables; to mean 'some object', quantify it: (exists (?_m) ...)}}
    :precondition (and (free ?m) (not (bound ?s ?_m))
                       (exists (?o - manipulator) (free ?o)))
    ; expect: error[MD0203]@+1 {{'?mm' is not a parameter of action 'pick'; did you mean '?m'?}}
    :effect (and (bound ?s ?mm) (not (free ?m)))))
