; Derived predicates: declared in :predicates, with matching arity, never changed by actions.
(define (domain d)
  (:requirements :strips :typing :derived-predicates)
  (:types block)
  ; expect: note@+1 {{its value follows from its (:derived ...) rule}}
  (:predicates (on ?x ?y - block) (above ?x ?y - block) (clear ?x - block))
  (:derived (above ?x ?y - block) (on ?x ?y))
  ; expect: error[MD0204]@+2 {{derived predicate 'clear' has 2 parameters here but 1 in :predicates}}
  ; expect: note@-3 {{'clear' is declared here with 1 parameter}}
  (:derived (clear ?x ?y - block) (on ?x ?y))
  ; expect: error[MD0200]@+2 {{derived predicate 'tower' is not declared in :predicates}}
  ; expect: note@+1 {{declare it in (:predicates ...) like any other predicate}}
  (:derived (tower ?x - block) (on ?x ?z))
  ; expect: error[MD0203]@-1 {{'?z' is not a variable of derived predicate 'tower'}}
  ; expect: note@-2 {{variables of 'tower' are ?x}}
  (:action stack :parameters (?x ?y - block) :precondition (clear ?y)
    ; expect: error[MD0209]@+1 {{'above' is a derived predicate: actions cannot change it}}
    :effect (and (on ?x ?y) (above ?x ?y))))
