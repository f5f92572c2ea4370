; A parent type that is never declared: one error per written occurrence, with did-you-mean.
; The type's ancestry is unknown afterwards, so it raises no mismatch errors of its own.
(define (domain d)
  (:requirements :strips :typing)
  (:types graspable - object
          ; expect: error[MD0101]@+1:26 {{unknown parent type 'graspbale' of 'sponge'; did you mean 'graspable'?}}
          sponge cloth - graspbale)
  (:predicates (held ?g - graspable))
  (:action a :parameters (?s - sponge) :precondition (held ?s) :effect (not (held ?s))))
