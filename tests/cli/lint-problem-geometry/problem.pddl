; The kitchen problem with a broken geometry block: lint checks it like a world.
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

; geometry:
; {
;   "frame": "jaco_base_link",
;   "objects": [
;     {"name": "table1",
;      "attributes": {"roi": {"plane": [[0.20, -0.50, 0.00], [0.20, 0.50, 0.00], [0.90, 0.50, 0.00]]}}},
;     {"name": "sponge1",
;      "attributes": {"axis": {"line": [[0.51, 0.25, "low"], [0.59, 0.25, 0.02]]}}},
;     {"name": "bottle1",
;      "attributes": {"axis": {"line": [[0.60, -0.20, 0.00], [0.60, -0.20, 0.25]]}}},
;     {"name": "cup1",
;      "attributes": {"axis": {"line": [[0.45, -0.05, 0.00], [0.45, -0.05, 0.10]]},
;                     "pouring-frame": {"frame": {"position": [0.45, -0.05, 0.16],
;                                                 "orientation": [0, 0, 0, 1]}}}}
;   ],
;   "manipulator": {"name": "jaco", "position": [0.30, 0.00, 0.40], "orientation": [1, 0, 0, 0]},
;   "reachability": {"sphere": {"center": [0.00, 0.00, 0.2755], "min_radius": 0.15, "max_radius": 0.90}}
; }
