; The paper's dialect and a few syntax slips; --fix repairs them and reports what is left.
(define (domain kitchen-slips)
  (:requirements :strips :negative-preconditions :typng)
  (:predicates (free ?m) (bound ?s ?m) (spare ?x))
  (:action grab
    :parameters (?s ?m)
    :precondition not(bound ?s ?m)
    :effect ((bound ?s ?m) (not (free ?m))))
  (:action drop
    :parameters (?s ?m)
    :precondition (bound ?s ?m)
    :effect (and (not (bound (?s) ?m)) (free ?m))))
