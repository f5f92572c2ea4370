; Each descriptor accepts some attribute kinds (man/mdesc-descriptors.7): a line cannot be reached,
; a point has no direction to move parallel to.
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
    ; expect: error[MD0306]@+4 {{'parallel-to' does not accept a point: 'top' is a point}}
    ; expect: note@+3 {{'parallel-to' accepts a line, plane or frame}}
    ; expect: note@-9 {{'top' is declared here}}
    ; expect: error[MD0306]@+1 {{'reachable' does not accept a line: 'axis' is a line}}
    :motion (and (parallel-to ?c top) (reachable ?c axis))))
    ; expect: note@-1 {{'reachable' accepts a point or frame}}
    ; expect: note@-14 {{'axis' is declared here}}
