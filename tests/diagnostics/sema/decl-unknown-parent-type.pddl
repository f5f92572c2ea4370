; A parent type that is never declared but close to one that is: a typo, a warning with the
; fix-it, once per written occurrence. Planners take it as a type of its own, so it is no
; error; its subtypes' ancestry is unknown afterwards, so they raise no mismatch errors.
(define (domain d)
  (:requirements :strips :typing)
  (:types graspable - object
          ; expect: warning[MD0101]@+1:26 {{parent type 'graspbale' of 'sponge' is not declared; did you mean 'graspable'?}}
          sponge cloth - graspbale)
  (:predicates (held ?g - graspable))
  (:action a :parameters (?s - sponge) :precondition (held ?s) :effect (not (held ?s))))
