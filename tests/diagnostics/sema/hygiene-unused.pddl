; Declarations nobody uses: a parameter, a predicate, an attribute (warnings, group `unused`).
(define (domain k)
  (:requirements :strips :typing :motion-descriptors)
  (:types cup manipulator)
  ; expect: warning[MD0401]@+1 {{predicate 'spare' is declared but never used}}
  (:predicates (free ?m - manipulator) (spare ?c - cup))
  ; expect: warning[MD0402]@+1 {{attribute 'handle' is declared but no :motion call uses it}}
  (:attributes (top ?c - cup) - point (handle ?c - cup) - line)
  ; expect: warning[MD0400]@+1 {{parameter '?d' of action 'pour' is never used}}
  (:action pour :parameters (?c ?d - cup ?m - manipulator) :precondition (free ?m)
    :effect (not (free ?m)) :motion (direction-of ?c top)))
