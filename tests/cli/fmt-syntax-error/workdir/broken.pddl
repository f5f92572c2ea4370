(define (domain broken)
  (:predicates (p))

  (:action a
    :parameters ()
    :precondition (and (p)
    :effect (not (p))))
