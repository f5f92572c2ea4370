; A feature used without its requirement flag: a warning (planners such as Fast Downward
; accept it, and IPC files often omit flags), once per flag at its first use, with a fix-it
; that adds the flag to (:requirements ...).
; expect: note@+2 {{add ':negative-preconditions' to (:requirements ...)}}
; expect: note@+1 {{add ':conditional-effects' to (:requirements ...)}}
(define (domain d) (:requirements :strips :typing)
  ; expect: note@-1 {{add ':disjunctive-preconditions' to (:requirements ...)}}
  ; expect: note@-2 {{add ':equality' to (:requirements ...)}}
  ; expect: note@-3 {{add ':universal-preconditions' to (:requirements ...)}}
  (:types cup)
  (:predicates (full ?c - cup) (clean ?c - cup))
  (:action fill :parameters (?c ?d - cup)
    ; expect: warning[MD0206]@+1 {{negative preconditions ('not' in a condition) used without the requirement ':negative-preconditions'}}
    :precondition (and (not (full ?c)) (not (full ?d))
                       ; expect: warning[MD0206]@+1 {{disjunctive preconditions ('or', 'imply') used without the requirement ':disjunctive-preconditions'}}
                       (or (clean ?c) (clean ?d))
                       ; expect: warning[MD0206]@+1 {{equality ('=' between objects) used without the requirement ':equality'}}
                       (not (= ?c ?d))
                       ; expect: warning[MD0206]@+1 {{universal preconditions ('forall' in a condition) used without the requirement ':universal-preconditions'}}
                       (forall (?e - cup) (clean ?e)))
    ; expect: warning[MD0206]@+1 {{conditional effects ('when', 'forall' in an effect) used without the requirement ':conditional-effects'}}
    :effect (and (full ?c) (when (clean ?d) (full ?d)))))
