; Types that are their own ancestors: each cycle is reported once, then cut.
(define (domain d)
  (:requirements :strips :typing)
  ; expect: error[MD0102]@+4:23 {{type 'c' is its own ancestor: a - b - c - a}}
  ; expect: note@+3:23 {{each type must descend from 'object' without coming back to itself}}
  ; expect: error[MD0102]@+2:29 {{type 'self' is its own ancestor: self - self}}
  ; expect: note@+1:29 {{each type must descend from 'object' without coming back to itself}}
  (:types a - b b - c c - a self - self)
  (:predicates (p ?x - a))
  (:action x :parameters (?y - b) :precondition (p ?y) :effect (not (p ?y))))
