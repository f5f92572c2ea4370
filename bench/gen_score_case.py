#!/usr/bin/env python3
"""Generates a scoring benchmark case: a domain with one `pick` action (two descriptor
calls), a world with N objects all pickable (N feasible grounded actions), and a trace of S
samples of a hand moving with noisy commands. Deterministic for a seed.

Usage: gen_score_case.py OUTDIR [--actions 2000] [--samples 2000] [--seed 1]
"""

import argparse
import json
import math
import os
import random

DOMAIN = """(define (domain bench)
  (:requirements :strips :typing :motion-descriptors)
  (:types item surface manipulator - object)
  (:predicates (free ?m - manipulator) (on ?o - item ?s - surface) (held ?o - item))
  (:attributes (axis ?o - item) - line (roi ?s - surface) - plane)
  (:action pick
    :parameters (?o - item ?s - surface ?m - manipulator)
    :precondition (and (free ?m) (on ?o ?s))
    :effect (and (held ?o) (not (on ?o ?s)) (not (free ?m)))
    :motion (and (perpendicular-to ?o axis) (direction-of ?o axis))))
"""


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("outdir")
    ap.add_argument("--actions", type=int, default=2000)
    ap.add_argument("--samples", type=int, default=2000)
    ap.add_argument("--seed", type=int, default=1)
    a = ap.parse_args()
    rng = random.Random(a.seed)
    os.makedirs(a.outdir, exist_ok=True)
    with open(os.path.join(a.outdir, "bench.pddl"), "w") as f:
        f.write(DOMAIN)
    objects = [{"name": "table1", "type": "surface",
                "attributes": {"roi": {"plane": [[0, -1, 0], [0, 1, 0], [1, 1, 0]]}}},
               {"name": "arm", "type": "manipulator"}]
    init = ["(free arm)"]
    for k in range(a.actions):
        x, y = rng.uniform(0.2, 0.9), rng.uniform(-0.6, 0.6)
        tilt = rng.choice([0.0, 1.0])  # standing or lying
        b = [x + 0.05 * tilt, y, 0.05 * (1 - tilt)]
        objects.append({"name": f"o{k}", "type": "item",
                        "attributes": {"axis": {"line": [[x, y, 0.0], b]}}})
        init.append(f"(on o{k} table1)")
    world = {"domain": "bench", "objects": objects, "init": init,
             "manipulator": {"name": "arm", "position": [0.3, 0.0, 0.4], "orientation": [0, 0, 0, 1]}}
    with open(os.path.join(a.outdir, "bench.world.json"), "w") as f:
        json.dump(world, f)
    p = [0.3, 0.0, 0.4]
    with open(os.path.join(a.outdir, "bench.trace.ndjson"), "w") as f:
        f.write(json.dumps({"mdesc_trace": 1, "period": 0.01}) + "\n")
        heading = rng.uniform(0, 2 * math.pi)
        for s in range(a.samples):
            heading += rng.gauss(0, 0.1)
            v = [0.08 * math.cos(heading), 0.08 * math.sin(heading), rng.gauss(-0.02, 0.02)]
            f.write(json.dumps({"t": round(s * 0.01, 2), "position": [round(c, 5) for c in p],
                                "linear": [round(c, 5) for c in v]}) + "\n")
            p = [p[i] + v[i] * 0.01 for i in range(3)]


if __name__ == "__main__":
    main()
