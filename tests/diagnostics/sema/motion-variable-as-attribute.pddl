; A ?variable where the attribute belongs (the paper's Listing 4 writes (rotate-around ?p ?frame)).
; When the object has an attribute of that name the fix-it drops the '?'.
(define (domain k)
  (:requirements :strips :typing :motion-descriptors)
  (:types graspable surface manipulator - object sponge cup - graspable table - surface)
  (:predicates (free ?m - manipulator) (on ?o - graspable ?s - surface))
  (:attributes (axis ?o - graspable) - line (roi ?s - surface) - plane
               (top ?c - cup) - point (pouring-frame ?c - cup) - frame)
  (:action use-all :parameters (?c - cup ?t - table ?m - manipulator)
    :precondition (and (free ?m) (on ?c ?t)) :effect (not (on ?c ?t))
    :motion (and (direction-of ?c axis) (direction-of ?t roi) (reachable ?c top)
                 (direction-of ?c pouring-frame)))
  (:action pour :parameters (?c - cup ?m - manipulator) :precondition (free ?m)
    :effect (not (free ?m))
    ; expect: error[MD0304]@+4 {{'?pouring-frame' is not a parameter of action 'pour'}}
    ; expect: note@+3 {{parameters of 'pour' are ?c ?m; tilt takes an object and one of its attributes}}
    ; expect: note@+2 {{did you mean the attribute 'pouring-frame' of ?c?}}
    ; expect: error[MD0304]@+1:60 {{'?m' is a parameter, but the second argument of 'direction-of' must be an attribute of ?c}}
    :motion (and (tilt ?c ?pouring-frame) (direction-of ?c ?m)))
    ; expect: note@-1:60 {{parameters of 'pour' are ?c ?m; direction-of takes an object and one of its attributes}}
    ; expect: note@-2:60 {{?c (cup) has axis (line), top (point), pouring-frame (frame)}}
)
