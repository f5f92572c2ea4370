#!/usr/bin/env bash
# Line and branch coverage of src/ by the test suite, with gcovr (Debian's package).
#
#   scripts/coverage.sh [CTEST_ARGS...]     e.g. scripts/coverage.sh -R 'Lint|Sema'
#
# Builds with GCC and --coverage into ${MDESC_COVERAGE_BUILD_DIR:-build-coverage} (-O1 -g, as the
# sanitizer build: -O0 makes the fit and recognition tests minutes long), clears the counters,
# runs ctest, and prints gcovr's summary of src/ without the ROS plugin (libmdesc_ros.so:
# src/live/ros_bridge.cpp, ros_plugin_entry.cpp, bag_bridge.cpp, which only the ROS end-to-end
# tests load, in a process of their own), then the files sorted by uncovered lines. Also writes
# $build/coverage/index.html (per-file, per-line) and $build/coverage/summary.json.
# Not part of the test command: it is a third build and the suite runs slower instrumented.
# MDESC_COVERAGE_ROS=1 counts the plugin too.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
build=${MDESC_COVERAGE_BUILD_DIR:-build-coverage}
scripts/deps.sh test
command -v gcovr >/dev/null || MDESC_EXTRA_PACKAGES=gcovr scripts/deps.sh build
if [[ -z ${MDESC_SHARED_DIR:-} && -d ../shared/corpus ]]; then
  export MDESC_SHARED_DIR=$(cd ../shared && pwd)
fi

# No ccache: its hits would not write the .gcno notes next to the objects of this tree.
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=g++ \
  "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g" "-DCMAKE_CXX_FLAGS=--coverage -fprofile-update=atomic" \
  -DCMAKE_EXE_LINKER_FLAGS=--coverage -DCMAKE_SHARED_LINKER_FLAGS=--coverage \
  -DCMAKE_MODULE_LINKER_FLAGS=--coverage -DCMAKE_CXX_COMPILER_LAUNCHER= \
  -DMDESC_BUILD_TESTS=ON -DMDESC_BUILD_BENCH=OFF -DMDESC_WERROR=ON >/dev/null
cmake --build "$build" -j "${MDESC_JOBS:-2}"

find "$build" -name '*.gcda' -delete
# Failures are reported but do not stop the report: the figures say what ran.
ctest_rc=0
ctest --test-dir "$build" -j "${MDESC_JOBS:-2}" --timeout 600 --no-tests=error "$@" \
  >"$build/coverage-ctest.log" 2>&1 || ctest_rc=$?
tail -n 3 "$build/coverage-ctest.log"

excludes=()
if [[ ${MDESC_COVERAGE_ROS:-0} != 1 ]]; then
  excludes=(--exclude "$root/src/live/ros_bridge\.cpp" --exclude "$root/src/live/ros_plugin_entry\.cpp"
            --exclude "$root/src/live/bag_bridge\.cpp")
fi
mkdir -p "$build/coverage"
# Branches: only those the source has (not the ones GCC adds for exceptions it may throw).
common=(--root "$root" --filter "$root/src/" "${excludes[@]}" --exclude-throw-branches
        --exclude-unreachable-branches --gcov-ignore-parse-errors -j "${MDESC_JOBS:-2}" "$build")
gcovr "${common[@]}" --print-summary --txt "$build/coverage/lines.txt" \
  --html-details "$build/coverage/index.html" --json-summary "$build/coverage/summary.json" \
  --json-summary-pretty | tail -n 3
echo "files with the most uncovered lines (all: $build/coverage/lines.txt):"
python3 - "$build/coverage/summary.json" "$root/" <<'EOF'
import json, sys
files = json.load(open(sys.argv[1]))["files"]
rows = sorted(files, key=lambda f: f["line_covered"] - f["line_total"])
for f in rows[:25]:
    missing = f["line_total"] - f["line_covered"]
    if missing:
        print(f"  {f['filename'].replace(sys.argv[2], '')}: {missing} of {f['line_total']} lines not run")
EOF
if ((ctest_rc)); then echo "coverage.sh: ctest failed (exit $ctest_rc), see $build/coverage-ctest.log" >&2; fi
exit $ctest_rc
