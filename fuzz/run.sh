#!/usr/bin/env bash
# Builds the libFuzzer harnesses (MDESC_FUZZ=ON, clang, ASan + UBSan) and runs each one in
# turn for SECONDS (default 60), with a 1 s timeout per input (MDESC_FUZZ_TIMEOUT) and leak
# detection on.
#
#   fuzz/run.sh [SECONDS] [HARNESS...]      e.g. fuzz/run.sh 600 fuzz_pddl
#
# Seed corpora are made at run time from domains/, examples/, tests/diagnostics/, fuzz/seeds/,
# the checked-in corpus fuzz/corpus/HARNESS/ and, when MDESC_SHARED_DIR (or ../shared) is
# there and MDESC_FUZZ_IPC is not 0, the IPC corpus. What the fuzzer adds is kept in
# $build/corpus/HARNESS/work and reused by the next run; crashing, leaking or slow inputs go to
# $build/findings/HARNESS/. Prints one line per harness (executions, exec/s, findings); exits 1
# if any harness found something.
#
# A campaign (docs/hardening.md): MDESC_FUZZ_RUNS=N stops each harness after N executions (or
# SECONDS, whichever comes first); MDESC_FUZZ_MERGE=1 then minimizes the working corpus and the
# checked-in one into fuzz/corpus/HARNESS/ (libFuzzer's -merge=1: the fewest, smallest files
# that keep every covered edge), which the test suite replays. Run campaigns with MDESC_FUZZ_IPC=0:
# the checked-in corpus must not hold copies of the IPC domains.
#
# Speed (docs/hardening.md): entropic scheduling is off (its per-feature bookkeeping was 40 %
# of the time, as every input touches thousands of features; MDESC_FUZZ_ENTROPIC=1 turns it
# on), ASan does not fill new allocations (max_malloc_fill_size=0: ASan never reported
# reads of uninitialised memory anyway; MSan would) and keeps a smaller quarantine (below),
# and inputs are at most 4 KiB.
#
# A new harness: fuzz/fuzz_NAME.cpp, a mdesc_add_fuzzer() line in fuzz/CMakeLists.txt, and a
# seeds_NAME function plus an entry in `harnesses` below.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
seconds=${1:-60}
shift || true
# MDESC_FUZZ_SANITIZE: the sanitizers of the harnesses (MDESC_SANITIZE's syntax), by default
# ASan + UBSan. A long campaign can run with "undefined;float-divide-by-zero" alone (several
# times the executions per second; ASan's allocator and shadow checks are most of the cost):
# crashes, UB, hangs and memory blow-ups are still found, and the merged corpus it leaves is
# replayed under ASan by the test suite's sanitizer build. Each set has its own build folder.
sanitize=${MDESC_FUZZ_SANITIZE:-address;undefined;float-divide-by-zero}
if [[ $sanitize == "address;undefined;float-divide-by-zero" ]]; then
  build=${MDESC_FUZZ_BUILD_DIR:-build-fuzz}
else
  build=${MDESC_FUZZ_BUILD_DIR:-build-fuzz-$(tr -c 'a-z0-9\n' - <<<"$sanitize" | cut -c1-40)}
fi
sep=$'\n;;@mdesc-fuzz-next-file\n'  # fuzz/fuzz_support.hpp kPairSeparator
if [[ -z ${MDESC_SHARED_DIR:-} && -d ../shared/corpus ]]; then MDESC_SHARED_DIR=$(cd ../shared && pwd); fi
ipc=${MDESC_SHARED_DIR:+$MDESC_SHARED_DIR/corpus/ipc}
[[ ${MDESC_FUZZ_IPC:-1} == 0 ]] && ipc=

# name:dictionary:max_len (bytes; larger seeds are cut by libFuzzer, not dropped). Trace lines
# are read one by one, so ten lines (1 KiB) reach every cross-line rule (time order, gaps) and
# run four times as many executions as 4 KiB. 4 KiB holds a kitchen-sized domain (every section
# kind, a few actions) or a domain and its world; the parser's limits and quadratic cases are
# the bad-input suite's (200,000 brackets, 4 MiB tokens), not the fuzzers'.
harnesses=(
  "fuzz_pddl:pddl.dict:4096"
  "fuzz_world:world.dict:4096"
  "fuzz_trace_ndjson:trace_ndjson.dict:1024"
  "fuzz_trace_csv:trace_csv.dict:1024"
)
# Value profiling (libFuzzer's comparison-operand feedback) finds magic numbers but costs about
# 30% of the executions: MDESC_FUZZ_VALUE_PROFILE=1 turns it on.
value_profile=${MDESC_FUZZ_VALUE_PROFILE:-0}
entropic=${MDESC_FUZZ_ENTROPIC:-0}
# Seconds of wall-clock time per input. Under `nice -n 19` on a busy machine one input can wait
# longer than 1 s for a core: campaigns there set MDESC_FUZZ_TIMEOUT=10 (a hang still is one).
timeout=${MDESC_FUZZ_TIMEOUT:-1}
# MDESC_FUZZ_NICE=19 runs the fuzzers (not the build and the seed making) at that niceness.
nice=${MDESC_FUZZ_NICE:-0}
# A 16 MB quarantine still holds every block freed during one input (use after free is caught);
# 256 MB made each input touch fresh pages, and page faults were a fifth of the time. No
# allocation stack is recorded per malloc (30 frames by default; recording them was a tenth of
# fuzz_pddl's time): a use after free is still caught, and rerunning the finding with
# ASAN_OPTIONS=malloc_context_size=30 shows where the block was allocated and freed.
asan_options=detect_leaks=1:allocator_may_return_null=1:max_malloc_fill_size=0:quarantine_size_mb=16
asan_options+=:malloc_context_size=0:allocator_release_to_os_interval_ms=-1

scripts/deps.sh fuzz
clang=$(command -v clang++-14 || command -v clang++ || true)
[[ -n $clang ]] || { echo "fuzz/run.sh: needs clang++ (scripts/deps.sh fuzz installs it)" >&2; exit 2; }
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
export CCACHE_BASEDIR=${CCACHE_BASEDIR:-$root}
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER="$clang" \
  -DMDESC_FUZZ=ON "-DMDESC_SANITIZE=$sanitize" -DMDESC_BUILD_TESTS=OFF -DMDESC_BUILD_BENCH=OFF "${launcher[@]}" >/dev/null

# ---- seed corpora (one file per seed, named by content hash so reruns do not duplicate) ----
put_seed() {  # put_seed DIR < content
  local tmp; tmp=$(mktemp)
  cat >"$tmp"
  mv "$tmp" "$1/$(sha1sum "$tmp" | cut -c1-16)"
}
pddl_files() {
  find domains examples tests/diagnostics tests/cli -name '*.pddl' 2>/dev/null | sort
  [[ -n $ipc && -d $ipc ]] && find "$ipc" -name '*.pddl' | sort
  return 0
}
seeds_fuzz_pddl() {
  local dir=$1 f d p
  while read -r f; do put_seed "$dir" <"$f"; done < <(pddl_files)
  # Domain + problem pairs, so that check_problem runs: each IPC domain with its problems.
  if [[ -n $ipc && -d $ipc ]]; then
    for d in "$ipc"/*/domain.pddl; do
      for p in "$(dirname "$d")"/*.pddl; do
        [[ $p == "$d" ]] && continue
        { cat "$d"; printf '%s' "$sep"; cat "$p"; } | put_seed "$dir"
      done
    done
  fi
  for p in examples/*/*.problem.pddl; do
    [[ -f $p ]] || continue
    { cat domains/"$(basename "$(dirname "$p")")".pddl; printf '%s' "$sep"; cat "$p"; } | put_seed "$dir"
  done
}
seeds_fuzz_world() {
  local dir=$1 w d
  for w in examples/*/*.json tests/cli/*/*.json; do
    [[ -f $w ]] || continue
    d=domains/$(basename "$(dirname "$w")").pddl
    [[ -f $d ]] || d=domains/kitchen.pddl
    { cat "$d"; printf '%s' "$sep"; cat "$w"; } | put_seed "$dir"
    put_seed "$dir" <"$w"
  done
}
seeds_traces() {  # seeds_traces DIR PATTERN...
  local dir=$1 f; shift
  for f in "$@"; do [[ -f $f ]] && put_seed "$dir" <"$f"; done
  return 0
}
seeds_fuzz_trace_ndjson() {
  seeds_traces "$1" fuzz/seeds/*.ndjson examples/*/*.ndjson examples/*/*.jsonl tests/*/*.ndjson tests/cli/*/*.ndjson
}
seeds_fuzz_trace_csv() {
  seeds_traces "$1" fuzz/seeds/*.csv examples/*/*.csv tests/*/*.csv tests/cli/*/*.csv
}

# ---- run ---------------------------------------------------------------------------------
wanted=("$@")
status=0
summary=()
for entry in "${harnesses[@]}"; do
  IFS=: read -r name dict max_len <<<"$entry"
  if ((${#wanted[@]})) && [[ " ${wanted[*]} " != *" $name "* ]]; then continue; fi
  if ! grep -q "mdesc_add_fuzzer($name " fuzz/CMakeLists.txt; then
    echo "fuzz/run.sh: $name is not built yet (no world reader?); skipped" >&2
    continue
  fi
  cmake --build "$build" -j "${MDESC_JOBS:-2}" --target "$name"
  corpus=$build/corpus/$name
  findings=$build/findings/$name
  rm -rf "$corpus/seed"
  mkdir -p "$corpus/seed" "$corpus/work" "$findings"
  "seeds_$name" "$corpus/seed"
  if [[ -d fuzz/corpus/$name ]]; then
    for f in fuzz/corpus/"$name"/*; do [[ -f $f ]] && cp "$f" "$corpus/seed/"; done
  fi
  log=$build/$name.log
  echo "fuzz/run.sh: $name for ${seconds}s ($(ls "$corpus/seed" | wc -l) seeds, $(ls "$corpus/work" | wc -l) in the working corpus)" >&2
  rc=0
  runs=()
  [[ -n ${MDESC_FUZZ_RUNS:-} ]] && runs=(-runs="$MDESC_FUZZ_RUNS")
  ASAN_OPTIONS=$asan_options UBSAN_OPTIONS=print_stacktrace=1 nice -n "$nice" \
    "$build/fuzz/$name" -max_total_time="$seconds" "${runs[@]}" -timeout="$timeout" -detect_leaks=1 \
    -rss_limit_mb=2048 -max_len="$max_len" -dict="fuzz/$dict" -artifact_prefix="$findings/" \
    -print_final_stats=1 -use_value_profile="$value_profile" -entropic="$entropic" \
    "$corpus/work" "$corpus/seed" >"$log" 2>&1 || rc=$?
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -1)
  rss=$(sed -n 's/^stat::peak_rss_mb: *//p' "$log" | tail -1)
  found=$(find "$findings" -type f | wc -l)
  result="clean"
  if ((rc != 0)); then
    result="FOUND (exit $rc): $(grep -m1 -E 'ERROR: |SUMMARY: |property violated' "$log" || echo "see $log")"
    status=1
  elif ((found)); then
    result="clean this run; $found earlier finding(s) in $findings"
  fi
  if ((rc == 0)) && [[ ${MDESC_FUZZ_MERGE:-0} == 1 ]]; then
    # Minimized into a new folder, then swapped in: the checked-in corpus stays whole if the
    # merge is interrupted. Only what the fuzzer made and what was checked in are merged.
    # -use_counters=0: every edge is kept, not every hit-count bucket (a third of the files).
    merged=$build/corpus/$name/merged
    rm -rf "$merged"
    mkdir -p "$merged" "fuzz/corpus/$name"
    ASAN_OPTIONS=$asan_options nice -n "$nice" "$build/fuzz/$name" -merge=1 -use_counters=0 \
      -max_len="$max_len" -timeout="$timeout" \
      "$merged" "fuzz/corpus/$name" "$corpus/work" >"$build/$name.merge.log" 2>&1
    rm -rf "fuzz/corpus/$name"
    mv "$merged" "fuzz/corpus/$name"
    result="$result; corpus $(ls "fuzz/corpus/$name" | wc -l) files, $(du -sk "fuzz/corpus/$name" | cut -f1) KiB"
  fi
  summary+=("$(printf '%-20s %12s execs %8s exec/s %6s MB  %s' "$name" "${execs:-?}" "${rate:-?}" "${rss:-?}" "$result")")
done
printf '%s\n' "${summary[@]}"
exit $status
