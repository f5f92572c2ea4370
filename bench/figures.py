#!/usr/bin/env python3
"""Collects benchmark figures into one JSON file, and compares two such files.

  figures.py time --label NAME --runs N [--per X] -- COMMAND...   append whole-process timings
                                                                 (median wall and CPU seconds)
                                                                 to the JSON lines on stdout
  figures.py collect --out FILE.json PARTS...   merge JSON lines (from `time`) and Google
                                                Benchmark JSON files into FILE.json
  figures.py compare OLD.json NEW.json          print every figure of both and NEW/OLD

A figure is {"value": number, "unit": text, "better": "lower"|"higher"}. CPU time is the
child's user + system time (wait4), which a loaded machine disturbs less than the wall clock.
"""

import argparse
import datetime
import json
import os
import statistics
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from time_process import run_once  # noqa: E402  (wall and child CPU seconds of one run)


def cmd_time(args):
    cmd = args.cmd[1:] if args.cmd and args.cmd[0] == "--" else args.cmd
    run_once(cmd)  # warm the page cache and the loader
    walls, cpus = zip(*(run_once(cmd) for _ in range(args.runs)))
    wall, cpu = statistics.median(walls), statistics.median(cpus)
    out = {f"{args.label}.wall_s": {"value": wall, "unit": "s", "better": "lower"},
           f"{args.label}.cpu_s": {"value": cpu, "unit": "s", "better": "lower"}}
    if args.per:
        out[f"{args.label}.rate_cpu"] = {"value": args.per / cpu, "unit": args.per_unit,
                                         "better": "higher"}
    print(json.dumps(out))


def gbench_figures(doc):
    figures = {}
    for b in doc.get("benchmarks", []):
        if b.get("run_type") == "aggregate" and b.get("aggregate_name") != "median":
            continue
        name = b.get("run_name", b["name"])
        figures[f"{name}.time"] = {"value": b["real_time"], "unit": b["time_unit"],
                                   "better": "lower"}
        for key, value in b.items():
            if key in ("items_per_second",):
                figures[f"{name}.{key}"] = {"value": value, "unit": "1/s", "better": "higher"}
            elif key.endswith("_us") or key.startswith("ns_per") or key in ("missed", "overruns"):
                unit = "ns" if key.startswith("ns_per") else "us" if key.endswith("_us") else "1"
                figures[f"{name}.{key}"] = {"value": value, "unit": unit, "better": "lower"}
    return figures


def cmd_collect(args):
    figures = {}
    for path in args.parts:
        with open(path) as f:
            text = f.read()
        if path.endswith(".jsonl"):
            for line in text.splitlines():
                if line.strip():
                    figures.update(json.loads(line))
        elif text.strip():
            figures.update(gbench_figures(json.loads(text)))
    commit = subprocess.run(["git", "rev-parse", "--short", "HEAD"], capture_output=True,
                            text=True).stdout.strip()
    doc = {"date": datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%dT%H:%MZ"),
           "commit": commit, "cpus": os.cpu_count(), "load": os.getloadavg()[0],
           "figures": dict(sorted(figures.items()))}
    with open(args.out, "w") as f:
        json.dump(doc, f, indent=1)
        f.write("\n")


def cmd_compare(args):
    with open(args.old) as f:
        old = json.load(f)
    with open(args.new) as f:
        new = json.load(f)
    print(f"old: {old.get('commit')} {old.get('date')}   new: {new.get('commit')} {new.get('date')}")
    print(f"{'figure':<60} {'old':>12} {'new':>12} {'new/old':>8}  unit")
    a, b = old["figures"], new["figures"]
    for name in sorted(set(a) | set(b)):
        x, y = a.get(name), b.get(name)
        fx = f"{x['value']:12.4g}" if x else f"{'-':>12}"
        fy = f"{y['value']:12.4g}" if y else f"{'-':>12}"
        ratio = f"{y['value'] / x['value']:8.3f}" if x and y and x["value"] else f"{'-':>8}"
        unit = (y or x)["unit"]
        better = (y or x).get("better", "")
        print(f"{name:<60} {fx} {fy} {ratio}  {unit} ({better} is better)")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    sub = ap.add_subparsers(dest="what", required=True)
    t = sub.add_parser("time")
    t.add_argument("--label", required=True)
    t.add_argument("--runs", type=int, default=5)
    t.add_argument("--per", type=float, default=0, help="work units per run, for a rate")
    t.add_argument("--per-unit", default="1/s")
    t.add_argument("cmd", nargs=argparse.REMAINDER)
    c = sub.add_parser("collect")
    c.add_argument("--out", required=True)
    c.add_argument("parts", nargs="*")
    m = sub.add_parser("compare")
    m.add_argument("old")
    m.add_argument("new")
    args = ap.parse_args()
    {"time": cmd_time, "collect": cmd_collect, "compare": cmd_compare}[args.what](args)


if __name__ == "__main__":
    main()
