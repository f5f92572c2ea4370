#!/usr/bin/env bash
# Times the whole `mdesc ground --reachable --count` process on the three large IPC pairs of
# docs/grounding.md (depot pfile22, rovers p40, satellite p36-HC) with bench/time_process.py (wall
# and child CPU, median and best), shows the peak memory from /usr/bin/time -v, and compares
# with Fast Downward's grounding phase (1.23 s, 9.54 s, 12.4 s). Target: >= 20x faster.
# Then runs the in-process benchmark of the applicable-in-state query on the kitchen world
# (target < 10 us per query).
#
# Usage: bench/ground.sh [RUNS]   (default 5). Needs $MDESC_SHARED_DIR or ../shared.
set -euo pipefail
cd "$(dirname "$0")/.."
runs=${1:-5}
build=${MDESC_BUILD_DIR:-build}
shared=${MDESC_SHARED_DIR:-../shared}
corpus="$shared/corpus/ipc"
[[ -d $corpus ]] || { echo "bench/ground.sh: no IPC corpus at $corpus" >&2; exit 2; }
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build" --target mdesc mdesc_ground_bench -j "${MDESC_JOBS:-2}" >/dev/null
mdesc="$build/bin/mdesc"

echo "mdesc ground --reachable --count, $runs runs each ($(nproc) CPUs, load $(cut -d' ' -f1 /proc/loadavg))"
while read -r label domain problem fd_seconds; do
  count=$("$mdesc" ground --reachable --count "$corpus/$domain" "$corpus/$problem")
  peak=$( { /usr/bin/time -v "$mdesc" ground --reachable --count "$corpus/$domain" \
              "$corpus/$problem" >/dev/null; } 2>&1 | sed -n 's/.*Maximum resident set size (kbytes): //p')
  echo "$label: $count actions, peak RSS $((peak / 1024)) MiB, Fast Downward grounding ${fd_seconds} s"
  python3 bench/time_process.py --runs "$runs" --label "  $label" -- \
    "$mdesc" ground --reachable --count "$corpus/$domain" "$corpus/$problem"
done <<'PAIRS'
depot-pfile22 depot/domain.pddl depot/pfile22.pddl 1.23
rovers-p40 rovers/domain.pddl rovers/p40.pddl 9.54
satellite-p36-HC satellite/domain.pddl satellite/p36-HC-pfile16.pddl 12.4
PAIRS
echo
"$build/bin/mdesc_ground_bench" --benchmark_repetitions=3 --benchmark_report_aggregates_only=true
