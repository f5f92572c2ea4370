#!/usr/bin/env bash
# Builds and runs the live-loop benchmark (Release): the real 100 Hz loop for
# MDESC_LIVE_BENCH_SECONDS (default 5) per case, reporting cycle work time and wake-up jitter
# (p50/p99/max, microseconds) as counters. realtime=1 asks for SCHED_FIFO + mlockall (root or
# CAP_SYS_NICE; the rt counter says whether it was granted).
# Usage: bench/live_loop.sh [extra Google Benchmark flags]
set -euo pipefail
cd "$(dirname "$0")/.."
build=${MDESC_BUILD_DIR:-build}
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build" --target mdesc_live_loop_bench -j "${MDESC_JOBS:-2}"
"$build/bin/mdesc_live_loop_bench" --benchmark_counters_tabular=true "$@"
