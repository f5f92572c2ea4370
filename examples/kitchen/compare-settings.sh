#!/bin/sh
# Every recognizer on the bundled study and on each realistic-operator setting of the
# simulator (make-study.sh --setting ...), side by side: evidence-backed top-1 and log-loss of
# each recognizer with its default parameters (or PARAMS.json of --params for all of them).
# With --check, exits 1 when the default recognizer is less accurate (top-1) or worse
# calibrated (log-loss) than argmax or maxent on any of them; the test suite runs it so.
#
# Usage: examples/kitchen/compare-settings.sh [--check] [EVAL_OPTION...]   (MDESC=path/to/mdesc)
set -eu
cd "$(dirname "$0")/../.."
mdesc=${MDESC:-build/bin/mdesc}
check=0
if [ "${1:-}" = --check ]; then check=1; shift; fi
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
MDESC=$mdesc examples/kitchen/make-study.sh --setting all "$tmp" >/dev/null
for s in study study-realistic study-base study-rest study-saturate study-hesitate study-shared study-events; do
  "$mdesc" eval domains/kitchen.pddl examples/kitchen/kitchen.world.json "$tmp/$s"/*.trace.ndjson \
    --recognizer all --format json -j 2 "$@" >"$tmp/$s.json"
done
python3 - "$tmp" "$check" <<'PY'
import json, sys
tmp, check = sys.argv[1], sys.argv[2] == "1"
settings = ["study", "study-realistic", "study-base", "study-rest", "study-saturate",
            "study-hesitate", "study-shared", "study-events"]
failed = []
rows = []
for s in settings:
    runs = json.load(open(f"{tmp}/{s}.json"))["runs"]
    fig = {r["recognizer"]: (r["summary"]["top1_accuracy"], r["summary"]["log_loss"]) for r in runs}
    rows.append((s, fig))
    default = runs[0]["recognizer"]
    for other in ("argmax", "maxent"):
        if fig[default][0] < fig[other][0] - 1e-12:
            failed.append(f"{s}: {default} top-1 {fig[default][0]:.3f} < {other} {fig[other][0]:.3f}")
        if fig[default][1] > fig[other][1] + 1e-12:
            failed.append(f"{s}: {default} log-loss {fig[default][1]:.3f} > {other} {fig[other][1]:.3f}")
names = list(rows[0][1].keys())
print("setting".ljust(16) + "".join(f"{n:>20}" for n in names))
print(" " * 16 + "".join(f"{'top-1  log-loss':>20}" for n in names))
for s, fig in rows:
    print(s.ljust(16) + "".join(f"{100 * fig[n][0]:>13.1f}% {fig[n][1]:>5.3f}" for n in names))
for f in failed:
    print("below a baseline:", f, file=sys.stderr)
sys.exit(1 if check and failed else 0)
PY
