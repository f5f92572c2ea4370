(define (domain d)
  (:requirements :strips)
  (:predicates (p)) ; expect: note[MD0009]:4 {{first defined here}}
  ; expect: error[MD0009]@+1:4 {{duplicate ':predicates' section}}
  (:predicates (q)) ; expect: note {{merge the two}}
  (:action a :parameters () :precondition (p) :effect (not (p))))
