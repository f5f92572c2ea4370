; An argument whose type can never be the parameter's: subtypes fit, supertypes may (an object
; may be a cup: the atom is then simply false for other objects), (either ...) fits when one
; alternative does. Only types that cannot overlap are an error.
(define (domain d)
  (:requirements :strips :typing)
  (:types graspable surface - object cup - graspable table - surface)
  ; expect: note@+1:25 {{parameter ?o of 'on' is declared here}}
  (:predicates (on ?o - graspable ?s - surface))
  (:action put :parameters (?c - cup ?t - table ?e - (either cup table) ?x - object)
    :precondition (and (on ?c ?t) (on ?e ?t) (on ?x ?x))
    ; expect: error[MD0205]@+1 {{argument 1 of 'on' must be a graspable, but '?t' is a table}}
    :effect (on ?t ?t)))
