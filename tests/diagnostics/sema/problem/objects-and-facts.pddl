; A problem: its objects, :init facts and goal against the domain's declarations.
; verify-domain: domain.pddl.inc
(define (problem p1)
  ; expect: warning[MD0210]@+1 {{problem 'p1' is for domain 'kitchn', but is checked against domain 'kitchen'}}
  (:domain kitchn)
  ; expect: error[MD0202]@+5 {{unknown type 'spnge'}}
  ; expect: error[MD0111]@+4 {{object 'cup1' is declared twice}}
  ; expect: note@+2 {{first declared here}}
  ; expect: warning[MD0406]@+2 {{object 'jaco' is already a constant of domain 'kitchen'}}
  (:objects cup1 - cup table1 - table
            s1 - spnge cup1 - cup jaco - manipulator box)
  (:init (on cup1 table1) (free jaco)
         ; expect: error[MD0200]@+1 {{undeclared predicate 'onn'; did you mean 'on'?}}
         (onn cup1 table1)
         ; expect: error[MD0201]@+1 {{unknown object 'cup2'; did you mean 'cup1'?}}
         (on cup2 table1)
         ; expect: note@* {{declare it in the problem's (:objects ...) or the domain's (:constants ...)}}
         ; expect: error[MD0204]@+1 {{predicate 'on' takes 2 arguments, but 1 is given}}
         (on cup1)
         ; expect: error[MD0205]@+2 {{argument 1 of 'on' must be a graspable, but 'table1' is a table}}
         ; expect: error[MD0205]@+1 {{argument 2 of 'on' must be a surface, but 'cup1' is a cup}}
         (on table1 cup1)
         ; An object has exactly its type: an untyped one is an object, never a graspable.
         ; expect: error[MD0205]@+1 {{argument 1 of 'on' must be a graspable, but 'box' is an object}}
         (on box table1)
         ; expect: error[MD0208]@+1 {{an :init fact cannot hold the variable '?x'}}
         (free ?x))
  ; expect: error[MD0203]@+1 {{'?y' is not bound by a quantifier}}
  (:goal (and (held cup1 jaco) (free ?y))))
