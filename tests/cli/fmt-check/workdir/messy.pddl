; A domain written in a hurry: fmt lays it out as domains/kitchen.pddl is.
(define (domain hurry) (:requirements :strips :typing :motion-descriptors)
(:types block table - object) (:predicates (on ?b - block ?t - table) (held ?b - block))
(:attributes (axis ?b - block) - line)
  ; grasp a block
(:action pick :parameters (?b - block ?t - table) :precondition (on ?b ?t)
:effect (and (held ?b) (not (on ?b ?t))) :motion (direction-of ?b axis)))
