; A reachable gate in :motion, not in the precondition: `ground` must drop the action for the
; cup out of the arm's reach, as the recognizer does (tests/ground/cli_test.cpp).
(define (domain motion-gate)
  (:requirements :strips :typing :motion-descriptors)
  (:types cup manipulator - object)
  (:predicates (free ?m - manipulator))
  (:attributes (top ?c - cup) - point)
  (:action touch
    :parameters (?c - cup ?m - manipulator)
    :precondition (free ?m)
    :effect (not (free ?m))
    :motion (and (direction-of ?c top) (reachable ?c top))))
