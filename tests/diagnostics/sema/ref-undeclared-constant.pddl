; A name in a domain's action must be a declared constant (IPC tyreworld's `wrench` is the
; classic case: Fast Downward rejects the domain).
(define (domain d)
  (:requirements :strips :typing)
  (:types tool nut)
  (:constants wrench - tool)
  (:predicates (have ?t - tool) (loose ?n - nut))
  (:action undo :parameters (?n - nut)
    ; expect: error[MD0201]@+2 {{undeclared constant 'jack'}}
    ; expect: note@+1 {{must be declared in (:constants ...)}}
    :precondition (and (have wrench) (have jack)
                       ; expect: error[MD0201]@+2 {{undeclared constant 'wrenhc'; did you mean 'wrench'?}}
                       ; expect: note@+1 {{must be declared in (:constants ...)}}
                       (have wrenhc))
    :effect (loose ?n)))
