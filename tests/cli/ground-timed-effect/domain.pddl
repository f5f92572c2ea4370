(define (domain timed)
  (:requirements :strips)
  (:predicates (ready) (done))
  (:action finish :parameters () :precondition (ready) :effect (at end (done))))
