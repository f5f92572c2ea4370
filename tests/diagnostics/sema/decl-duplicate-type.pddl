; A type declared again with nothing new is a warning; declared again with another parent it
; gains that parent (multiple inheritance, as IPC storage writes it), which is fine.
(define (domain d)
  (:requirements :strips :typing)
  (:types surface area - object
          area crate - surface
          ; expect: note@-1:16 {{first declared here}}
          ; expect: warning[MD0100]@+1:11 {{type 'crate' is declared again with nothing new}}
          crate - surface)
  (:predicates (on ?x - surface))
  ; `?x - area` fits `(on ?x - surface)` through the second parent.
  (:action a :parameters (?x - area) :precondition (on ?x) :effect (not (on ?x))))
