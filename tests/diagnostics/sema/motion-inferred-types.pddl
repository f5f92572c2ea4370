; Paper style: untyped parameters whose type a unary predicate named like a type gives,
; (sponge ?s). The attribute check then works as for typed parameters; where nothing says what
; a parameter is, it waits for the world (lint --world), except for the attribute's kind.
(define (domain k)
  (:requirements :strips :typing :motion-descriptors)
  (:types graspable surface - object sponge - graspable table - surface)
  (:predicates (sponge ?x) (table ?x) (holding ?x))
  (:attributes (axis ?o - graspable) - line (roi ?s - surface) - plane (tip ?s - sponge) - point)
  (:action wipe :parameters (?s ?t ?x)
    :precondition (and (holding ?s) (sponge ?s) (table ?t))
    :effect (not (holding ?s))
    ; expect: error[MD0305]@+3 {{'roi' is not an attribute of ?s (sponge)}}
    ; expect: note@+2 {{?s (sponge) has axis (line), tip (point)}}
    ; expect: note@-6 {{'roi' is declared for surface}}
    :motion (and (direction-of ?s roi) (parallel-to ?t roi) (direction-of ?x roi)
                 ; ?x is untyped: whether it has `axis` waits for the world, but no `axis` is a point.
                 ; expect: error[MD0306]@+2 {{'reachable' does not accept a line: 'axis' is a line}}
                 ; expect: note@+1 {{'reachable' accepts a point or frame}}
                 (reachable ?x axis) (reachable ?s tip))))
                 ; expect: note@-12 {{'axis' is declared here}}
