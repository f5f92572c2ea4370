; A descriptor call without its attribute, (direction-of ?s): the error says which attributes
; the object has; when exactly one fits, the fix-it adds it.
(define (domain paper)
  (:requirements :strips :typing :negative-preconditions :motion-descriptors)
  (:types graspable surface manipulator pot - object sponge ladle - graspable table - surface)
  (:predicates (free ?m) (bound ?o ?m) (on ?o ?s) (clean ?t)
               (sponge ?x) (table ?x) (manipulator ?x) (pot ?x) (ladle ?x))
  (:attributes (axis ?o - graspable) - line (roi ?s - surface) - plane (frame ?p - pot) - frame)
  (:action pick :parameters (?s ?t ?m)
    :precondition (and (free ?m) (sponge ?s) (table ?t) (manipulator ?m) (on ?s ?t))
    :effect (and (bound ?s ?m) (not (free ?m)) (not (on ?s ?t)))
    ; expect: error[MD0301]@+3 {{'direction-of' is missing its attribute: which attribute of '?s' should the motion follow?}}
    ; expect: note@+2 {{'direction-of' takes 2 arguments: an object and one of its attributes}}
    ; expect: note@+1 {{?s (sponge) has axis (line)}}
    :motion (direction-of ?s))
  (:action use :parameters (?p ?t ?l) :precondition (and (pot ?p) (table ?t) (ladle ?l) (clean ?t))
    :effect (not (clean ?t)) :motion (and (rotate-around ?p frame) (direction-of ?t roi) (tilt ?l axis))))
