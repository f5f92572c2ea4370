; Functions: declared, used with their arity. (increase (total-cost) N) needs only
; :action-costs; any other function needs :numeric-fluents.
; expect: note@+2 {{add ':numeric-fluents' to (:requirements ...)}}
(define (domain d)
  (:requirements :strips :typing :action-costs)
  (:types truck)
  (:predicates (ready ?t - truck))
  ; expect: note@+2 {{'fuel' is declared here with 1 parameter}}
  ; expect: warning[MD0206]@+1 {{numeric fluents (:functions, numeric conditions and effects) used without the requirement ':numeric-fluents'}}
  (:functions (total-cost) - number (fuel ?t - truck) - number)
  (:action go :parameters (?t - truck)
    ; expect: error[MD0204]@+1 {{function 'fuel' takes 1 argument, but 0 are given}}
    :precondition (and (ready ?t) (> (fuel) 1))
    ; expect: error[MD0207]@+1 {{undeclared function 'total-cots'; did you mean 'total-cost'?}}
    :effect (and (not (ready ?t)) (increase (total-cost) 1) (increase (total-cots) 1))))
