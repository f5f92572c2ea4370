; A small domain with nothing to report: lint prints nothing and exits 0.
(define (domain clean)
  (:requirements :strips :typing :negative-preconditions)
  (:types block)
  (:predicates (clear ?b - block) (held ?b - block))
  (:action take
    :parameters (?b - block)
    :precondition (and (clear ?b) (not (held ?b)))
    :effect (and (held ?b) (not (clear ?b)))))
