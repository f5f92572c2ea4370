#!/usr/bin/env bash
# Times the whole `mdesc lint` process: on a generated ~3 MB motion domain (reports MB/s) and
# on domains/kitchen.pddl (reports ms), then runs the in-process Google Benchmark.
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

# Prints "WALL_S CPU_S" per run of `mdesc lint FILE`, which must exit 0 (a clean domain).
time_runs() {
  local file=$1
  for _ in $(seq "$runs"); do
    /usr/bin/time -f "%e %U %S" -o "$build/bench/time.txt" "$mdesc" lint "$file" >/dev/null
    awk '{printf "%.4f %.4f\n", $1, $2 + $3}' "$build/bench/time.txt"
  done
}

# Median and best of column $2 of file $1, in ms.
stats() {
  sort -n -k"$2" "$1" | awk -v k="$2" '{ v[NR] = $k } END { printf "%.1f %.1f", v[int((NR + 1) / 2)] * 1000, v[1] * 1000 }'
}

report() {
  local name=$1 file=$2 runs_file="$build/bench/runs.txt"
  time_runs "$file" >"$runs_file"
  read -r wall_med wall_best <<<"$(stats "$runs_file" 1)"
  read -r cpu_med cpu_best <<<"$(stats "$runs_file" 2)"
  awk -v name="$name" -v bytes="$(stat -c %s "$file")" -v wm="$wall_med" -v wb="$wall_best" \
      -v cm="$cpu_med" -v cb="$cpu_best" 'BEGIN {
    mb = bytes / 1e6
    printf "%-22s %7.3f MB  wall median %7.1f ms (best %7.1f)  cpu median %7.1f ms (best %7.1f)\n", name, mb, wm, wb, cm, cb
    if (wm > 0 && cm > 0)
      printf "%-22s %7s     %.1f MB/s by wall time, %.1f MB/s by cpu time (medians)\n", "", "", mb / (wm / 1000), mb / (cm / 1000)
  }'
}

echo "mdesc lint, $runs runs each ($(nproc) CPUs, load $(cut -d' ' -f1 /proc/loadavg))"
report "generated (3 MB)" "$domain"
report "domains/kitchen.pddl" domains/kitchen.pddl
echo
MDESC_BENCH_DOMAIN="$domain" "$build/bin/mdesc_lint_bench" --benchmark_repetitions=3 \
  --benchmark_report_aggregates_only=true
