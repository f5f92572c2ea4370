#!/usr/bin/env python3
"""Writes a kitchen world with N sponges on the table (N feasible `pick` actions, each with a
:motion of two descriptors) and a trace of S seconds at 100 Hz moving across them, for the
`mdesc live` benchmark (bench/live_cli.sh).

Deterministic (seeded): the same arguments give the same bytes.

Usage: gen_live_world.py [--objects 1000] [--seconds 10] [--seed 1] OUT.world.json OUT.trace.ndjson
"""

import argparse
import json
import random


def world(n: int, rng: random.Random) -> dict:
    objects = [
        {"name": "table1", "type": "table",
         "attributes": {"roi": {"plane": [[0.2, -0.5, 0.0], [0.2, 0.5, 0.0], [0.9, 0.5, 0.0]]}}},
        {"name": "jaco", "type": "manipulator"},
    ]
    init = ["(free jaco)"]
    for i in range(n):
        x, y = round(rng.uniform(0.3, 0.8), 4), round(rng.uniform(-0.4, 0.4), 4)
        objects.append({"name": f"sponge{i}", "type": "sponge",
                        "attributes": {"axis": {"line": [[x, y, 0.02], [round(x + 0.08, 4), y, 0.02]]}}})
        init.append(f"(on sponge{i} table1)")
    return {
        "domain": "kitchen",
        "frame": "jaco_base_link",
        "objects": objects,
        "init": init,
        "manipulator": {"name": "jaco", "position": [0.3, 0.0, 0.4], "orientation": [1, 0, 0, 0]},
    }


def trace(seconds: float, rng: random.Random):
    # A slow sweep with a little deterministic wobble: the costs change every cycle.
    yield {"mdesc_trace": 1, "period": 0.01}
    p = [0.3, 0.0, 0.4]
    for k in range(int(round(seconds * 100)) + 1):
        v = [0.05, round(0.03 * rng.uniform(-1, 1), 4), -0.02]
        yield {"t": round(k * 0.01, 2), "position": [round(c, 5) for c in p], "linear": v}
        p = [c + 0.01 * d for c, d in zip(p, v)]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--objects", type=int, default=1000)
    ap.add_argument("--seconds", type=float, default=10.0)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("world")
    ap.add_argument("trace")
    a = ap.parse_args()
    rng = random.Random(a.seed)
    with open(a.world, "w") as f:
        json.dump(world(a.objects, rng), f, indent=1)
        f.write("\n")
    with open(a.trace, "w") as f:
        for line in trace(a.seconds, rng):
            f.write(json.dumps(line) + "\n")


if __name__ == "__main__":
    main()
