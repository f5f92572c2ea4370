; A parent type used in a type list but never declared itself is a type all the same, below
; object, as Fast Downward takes it: one warning at its first use, and it may then be used
; like any declared type (parameters, predicates, constants), without errors.
(define (domain transport)
  (:requirements :strips :typing)
  ; expect: warning[MD0101]@+2:19 {{parent type 'vehicle' of 'truck' is not declared; it is taken as a type of its own, below object}}
  ; expect: note@+1 {{declare it, e.g. 'vehicle - object' in (:types ...)}}
  (:types truck - vehicle
          plane - vehicle
          place)
  (:constants depot - place)
  (:predicates (at ?v - vehicle ?p - place))
  (:action drive :parameters (?t - truck ?to - place)
    :precondition (at ?t depot) :effect (and (at ?t ?to) (not (at ?t depot))))
  (:action park :parameters (?v - vehicle) :precondition (at ?v depot) :effect (not (at ?v depot))))
