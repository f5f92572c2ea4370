; :motion and :attributes without :motion-descriptors: one warning, with a fix-it adding it.
; expect: note@+2 {{add ':motion-descriptors' to (:requirements ...)}}
(define (domain k)
  (:requirements :strips :typing)
  (:types cup manipulator)
  (:predicates (free ?m - manipulator))
  ; expect: warning[MD0206]@+1 {{motion descriptors (:motion, :attributes) used without the requirement ':motion-descriptors'}}
  (:attributes (top ?c - cup) - point)
  (:action pour :parameters (?c - cup ?m - manipulator) :precondition (free ?m)
    :effect (not (free ?m)) :motion (direction-of ?c top)))
