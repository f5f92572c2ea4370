; An undeclared predicate is reported at every use, with did-you-mean, and never again as an
; arity error. A type used as a predicate gets a hint on how to type the parameter instead.
(define (domain d)
  (:requirements :strips :typing)
  (:types cup table)
  (:predicates (on ?c - cup ?t - table) (clean ?t - table))
  (:action put :parameters (?c - cup ?t ?u - table)
    ; expect: error[MD0200]@+1 {{undeclared predicate 'onn'; did you mean 'on'?}}
    :precondition (and (onn ?c ?t ?u) (clean ?t)
                       ; expect: error[MD0200]@+2 {{undeclared predicate 'cup'}}
                       ; expect: note@+1 {{'cup' is a type; to require it, type the parameter}}
                       (cup ?u))
    ; expect: error[MD0200]@+1 {{undeclared predicate 'onn'}}
    :effect (and (on ?c ?t) (onn ?c ?u))))
