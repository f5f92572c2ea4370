; Warnings alone do not fail lint (exit 0), unless --werror or -W error=X.
(define (domain warned)
  (:requirements :strips)
  (:predicates (ready) (spare))
  (:action go :parameters (?unused) :precondition (ready) :effect (not (ready))))
