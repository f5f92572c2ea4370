; A call without its attribute says which attributes the object has. When exactly one of them
; fits the descriptor, the fix-it inserts it: it is the only call that can be meant.
(define (domain k)
  (:requirements :strips :typing :motion-descriptors)
  (:types graspable surface manipulator - object sponge cup - graspable table - surface)
  (:predicates (free ?m - manipulator) (on ?o - graspable ?s - surface))
  (:attributes (axis ?o - graspable) - line (roi ?s - surface) - plane
               (top ?c - cup) - point (pouring-frame ?c - cup) - frame)
  (:action wipe :parameters (?t - table ?s - sponge ?m - manipulator)
    :precondition (and (free ?m) (on ?s ?t)) :effect (not (on ?s ?t))
    ; expect: error[MD0301]@+3 {{'parallel-to' is missing its attribute: which attribute of '?t' should the motion follow?}}
    ; expect: note@+2 {{'parallel-to' takes 2 arguments: an object and one of its attributes}}
    ; expect: note@+1 {{?t (table) has roi (plane)}}
    :motion (and (parallel-to ?t) (perpendicular-to ?s axis)))
  (:action pour :parameters (?c - cup ?m - manipulator) :precondition (free ?m)
    :effect (not (free ?m))
    ; expect: error[MD0301]@+5:19 {{'direction-of' is missing its attribute}}
    ; expect: note@+4:19 {{takes 2 arguments: an object and one of its attributes}}
    ; expect: note@+3:19 {{?c (cup) has axis (line), top (point), pouring-frame (frame)}}
    ; expect: error[MD0301]@+2:36 {{'angle-between' needs DEG as its third argument}}
    ; expect: note@+1:36 {{a call is written (angle-between ?object attribute DEG)}}
    :motion (and (direction-of ?c) (angle-between ?c pouring-frame) (reachable ?c top))))
