#!/usr/bin/env bash
# Runs every benchmark and writes their figures to one JSON file (bench/figures.py collect):
#   score     whole `mdesc score` processes on a generated 2,000 actions x 2,000 samples case
#             (wall and CPU medians, action-samples per CPU second)
#   ground    whole `mdesc ground --reachable --count` processes on three large IPC problems
#             (when the corpus is at $MDESC_SHARED_DIR/corpus/ipc or ../shared/corpus/ipc)
#   kernels   Google Benchmark: descriptor costs scalar vs batch (ns per action-sample), the
#             engine step per recognizer, the live loop at 100 Hz (work p50/p99, missed
#             deadlines), grounding queries, lint and fit
# Compare two runs with bench/compare.sh OLD.json NEW.json.
#
# Usage: bench/all.sh OUT.json [RUNS]   (RUNS whole-process runs per case, default 5;
#        MDESC_LIVE_BENCH_SECONDS per live case, default 2)
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:?usage: bench/all.sh OUT.json [RUNS]}
runs=${2:-5}
build=${MDESC_BUILD_DIR:-build}
shared=${MDESC_SHARED_DIR:-../shared}
export MDESC_LIVE_BENCH_SECONDS=${MDESC_LIVE_BENCH_SECONDS:-2}
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DMDESC_BUILD_BENCH=ON >/dev/null
benches=(descriptor score live_loop ground lint fit)
targets=(mdesc)
for b in "${benches[@]}"; do targets+=("mdesc_${b}_bench"); done
cmake --build "$build" -j "${MDESC_JOBS:-2}" --target "${targets[@]}" >/dev/null
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mdesc="$build/bin/mdesc"
figures() { python3 bench/figures.py "$@"; }

echo "score (whole process, $runs runs each)" >&2
python3 bench/gen_score_case.py "$tmp/case" --actions 2000 --samples 2000 >/dev/null
c="$tmp/case"
feasible=$("$mdesc" ground --count "$c/bench.pddl" "$c/bench.world.json")
work=$((feasible * 2000))
for fmt in "ndjson --top 1" "csv --top 3" "text"; do
  label="score.${fmt%% *}"
  # shellcheck disable=SC2086  # $fmt is the format and its options
  figures time --label "$label" --runs "$runs" --per "$work" --per-unit "action-samples/s" -- \
    "$mdesc" score "$c/bench.pddl" "$c/bench.world.json" "$c/bench.trace.ndjson" \
    --format $fmt >>"$tmp/process.jsonl"
done

corpus="$shared/corpus/ipc"
if [[ -d $corpus ]]; then
  echo "ground (whole process, $runs runs each)" >&2
  while read -r label domain problem; do
    figures time --label "ground.$label" --runs "$runs" -- \
      "$mdesc" ground --reachable --count "$corpus/$domain" "$corpus/$problem" >>"$tmp/process.jsonl"
  done <<'PAIRS'
depot-pfile22 depot/domain.pddl depot/pfile22.pddl
rovers-p40 rovers/domain.pddl rovers/p40.pddl
satellite-p36-HC satellite/domain.pddl satellite/p36-HC-pfile16.pddl
PAIRS
else
  echo "ground: no IPC corpus at $corpus, skipped" >&2
fi

for b in "${benches[@]}"; do
  echo "mdesc_${b}_bench" >&2
  extra=()
  [[ $b == live_loop ]] || extra=(--benchmark_repetitions=3 --benchmark_report_aggregates_only=true)
  "$build/bin/mdesc_${b}_bench" "${extra[@]}" --benchmark_out="$tmp/$b.json" \
    --benchmark_out_format=json >/dev/null
done
figures collect --out "$out" "$tmp/process.jsonl" "$tmp"/*.json
echo "wrote $out" >&2
