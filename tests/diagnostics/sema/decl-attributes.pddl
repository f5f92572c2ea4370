; Attribute declarations: the kind must be point, line, plane or frame; an attribute belongs to
; exactly one object; declaring it again for the same type or a subtype is a duplicate (for an
; unrelated type it is a separate attribute of the same name).
(define (domain d)
  (:requirements :strips :typing :motion-descriptors)
  (:types graspable surface - object cup - graspable)
  (:predicates (held ?g - graspable))
  ; expect: error[MD0109]@+2 {{unknown attribute kind 'lines'; did you mean 'line'?}}
  ; expect: note@+1 {{the kinds are point, line, plane and frame}}
  (:attributes (roi ?s - surface) - lines
               ; expect: error[MD0110]@+2 {{attribute 'grip' has 2 parameters}}
               ; expect: note@+1 {{write it as (NAME ?x - TYPE) - KIND}}
               (grip ?a ?b) - frame
               ; expect: note@+1 {{first declared here for graspable}}
               (axis ?g - graspable) - line
               ; expect: error[MD0106]@+1 {{attribute 'axis' is declared twice for cup}}
               (axis ?c - cup) - line
               (axis ?s - surface) - line)
  (:action lift :parameters (?c - cup ?s - surface) :precondition (held ?c)
    :effect (not (held ?c))
    :motion (and (direction-of ?c axis) (direction-of ?s axis) (direction-of ?s roi)
                 (direction-of ?c grip))))
