(define (problem p) (:domain kitchen)
  (:objects jaco - manipulator t1 - table)
  (:init (free jaco) (clean t2))
  (:goal (clean t1)))
