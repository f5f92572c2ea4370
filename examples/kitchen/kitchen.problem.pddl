; The kitchen world of the paper's study as a PDDL problem: the same objects and facts as
; kitchen.world.json. Geometry (attributes, manipulator pose, reachability) is in
; kitchen.geometry.json:
;   mdesc ground domains/kitchen.pddl examples/kitchen/kitchen.problem.pddl \
;       --geometry examples/kitchen/kitchen.geometry.json
(define (problem kitchen-study)
  (:domain kitchen)
  (:objects table1 - table
            sponge1 - sponge
            bottle1 - bottle
            cup1 - cup
            water1 - liquid
            jaco - manipulator)
  (:init (free jaco)
         (on sponge1 table1) (on bottle1 table1) (on cup1 table1)
         (empty cup1)
         (contains bottle1 water1))
  (:goal (and (clean table1) (contains cup1 water1))))
