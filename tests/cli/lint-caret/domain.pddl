; The paper's dialect and a few syntax slips, each reported once with a caret.
(define (domain kitchen-slips)
  (:requirements :strips :negative-preconditions :typng)
  (:predicates (free ?m) (bound ?s ?m))
  (:action grab
    :parameters (?s ?m)
    :precondition not(bound ?s ?m)
    :effect ((bound ?s ?m) (not (free ?m))))
  (:action drop
    :parameters (?s ?m)
    :precondition (bound ?s ?m)
    :effect (and (not (bound (?s) ?m)) (free ?m))))
