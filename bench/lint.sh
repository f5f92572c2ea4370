#!/usr/bin/env bash
# Times the whole `mdesc lint` process (bench/time_process.py: wall clock and the child's CPU
# time, at microsecond resolution) on a generated ~3 MB motion domain and on
# domains/kitchen.pddl, then runs the in-process Google Benchmark.
# Targets (issue 2): >= 50 MB/s on the 3 MB file, < 10 ms for kitchen.pddl.
#
# Usage: bench/lint.sh [RUNS]    (default 11 runs; the median and the best are printed)
# Wall time is what a user waits; CPU time (user + sys) is what the machine spent, and is the
# steadier figure on a loaded machine.
set -euo pipefail
cd "$(dirname "$0")/.."
runs=${1:-11}
build=${MDESC_BUILD_DIR:-build}
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build" --target mdesc mdesc_lint_bench -j "${MDESC_JOBS:-2}" >/dev/null
mdesc="$build/bin/mdesc"
domain="$build/bench/generated-motion-3mb.pddl"
mkdir -p "$(dirname "$domain")"
python3 bench/gen_motion_domain.py --mb 3 --seed 1 "$domain"

report() {
  python3 bench/time_process.py --runs "$runs" --bytes "$(stat -c %s "$2")" --label "$1" -- \
    "$mdesc" lint "$2"
}

echo "mdesc lint, $runs runs each ($(nproc) CPUs, load $(cut -d' ' -f1 /proc/loadavg))"
report "generated (3 MB)" "$domain"
report "domains/kitchen.pddl" domains/kitchen.pddl
echo
MDESC_BENCH_DOMAIN="$domain" "$build/bin/mdesc_lint_bench" --benchmark_repetitions=3 \
  --benchmark_report_aggregates_only=true
