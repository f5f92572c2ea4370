#!/usr/bin/env bash
# Times the whole `mdesc score` process on a generated case of 2,000 feasible actions x 2,000
# samples (bench/gen_score_case.py) and reports action-samples per second (target >= 20 M/s on
# one core), then the in-process per-cycle latency of the recognizer for 1,000 feasible
# actions (bench/score_bench.cpp; target p99 < 100 us).
#
# Usage: bench/score.sh [RUNS]   (default 5)
set -euo pipefail
cd "$(dirname "$0")/.."
runs=${1:-5}
build=${MDESC_BUILD_DIR:-build}
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build" --target mdesc mdesc_score_bench -j "${MDESC_JOBS:-2}" >/dev/null
case_dir=$(mktemp -d)
trap 'rm -rf "$case_dir"' EXIT
python3 bench/gen_score_case.py "$case_dir" --actions 2000 --samples 2000
mdesc="$build/bin/mdesc"
feasible=$("$mdesc" ground --count "$case_dir/bench.pddl" "$case_dir/bench.world.json")
echo "feasible actions: $feasible, samples: 2000 ($(nproc) CPUs, load $(cut -d' ' -f1 /proc/loadavg))"
for fmt in "ndjson --top 1" "csv --top 3"; do
  # shellcheck disable=SC2086
  out=$(python3 bench/time_process.py --runs "$runs" --label "score --format $fmt" -- \
        "$mdesc" score "$case_dir/bench.pddl" "$case_dir/bench.world.json" \
        "$case_dir/bench.trace.ndjson" --format $fmt)
  echo "$out"
  for what in wall cpu; do
    ms=$(echo "$out" | sed -n "s/.*$what median *\([0-9.]*\) ms.*/\1/p" | head -1)
    [[ -n $ms ]] && python3 -c "print(f'  action-samples per second ($what): {$feasible*2000/($ms/1e3)/1e6:.1f} M/s')"
  done
done
"$build/bin/mdesc_score_bench" --benchmark_repetitions=3 --benchmark_report_aggregates_only=true
