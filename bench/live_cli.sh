#!/usr/bin/env bash
# Times `mdesc live` as a user runs it: the kitchen domain with N sponges on the table (N
# feasible pick actions, default 1,000), the sim arm following a replayed 100 Hz trace, ndjson
# output to /dev/null. Prints the binary's own cycle statistics (work time and wake-up jitter,
# p50/p99/max) for a run with the normal scheduler and one with --realtime (SCHED_FIFO; needs
# CAP_SYS_NICE or `ulimit -r`, else mdesc says it was not granted).
# Usage: bench/live_cli.sh [OBJECTS] [SECONDS]     (MDESC_BUILD_DIR, default build)
set -euo pipefail
cd "$(dirname "$0")/.."
objects=${1:-1000}
seconds=${2:-10}
build=${MDESC_BUILD_DIR:-build}
if [[ ! -x "$build/bin/mdesc" ]]; then
  cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
  cmake --build "$build" --target mdesc -j "${MDESC_JOBS:-2}"
fi
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
python3 bench/gen_live_world.py --objects "$objects" --seconds "$seconds" \
  "$tmp/many.world.json" "$tmp/sweep.trace.ndjson"
echo "feasible actions: $("$build/bin/mdesc" ground domains/kitchen.pddl "$tmp/many.world.json" --count)"
for mode in normal realtime; do
  extra=()
  [[ $mode == realtime ]] && extra=(--realtime)
  echo "== $mode: mdesc live domains/kitchen.pddl many.world.json --input replay:sweep.trace.ndjson --format ndjson ${extra[*]}"
  "$build/bin/mdesc" live domains/kitchen.pddl "$tmp/many.world.json" \
    --input "replay:$tmp/sweep.trace.ndjson" --format ndjson "${extra[@]}" \
    >/dev/null 2>"$tmp/err" || { cat "$tmp/err"; exit 1; }
  grep '^mdesc live' "$tmp/err"
done
