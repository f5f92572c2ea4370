; Conditions and effects share a syntax; sema says which constructs stand where.
(define (domain d)
  (:requirements :adl)
  (:types cup)
  (:predicates (full ?c - cup) (clean ?c - cup))
  (:action fill :parameters (?c - cup)
    ; expect: error[MD0208]@+1 {{'when' (a conditional effect) cannot stand in a precondition}}
    :precondition (when (clean ?c) (full ?c))
    ; expect: error[MD0208]@+1 {{'or' cannot stand in an effect}}
    :effect (and (or (full ?c) (clean ?c))
                 ; expect: error[MD0208]@+1 {{'exists' cannot stand in an effect}}
                 (exists (?d - cup) (full ?d))
                 ; expect: error[MD0208]@+1 {{a negated non-atom cannot stand in an effect}}
                 (not (and (full ?c)))
                 ; expect: error[MD0208]@+1 {{a number cannot be an argument of a predicate}}
                 (full 3))))
