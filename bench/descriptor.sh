#!/usr/bin/env bash
# Builds and runs the descriptor batch-cost benchmark (Release). Prints action-samples/s as
# items_per_second. Usage: bench/descriptor.sh [extra Google Benchmark flags]
set -euo pipefail
cd "$(dirname "$0")/.."
build=${MDESC_BUILD_DIR:-build}
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build" --target mdesc_descriptor_bench -j "${MDESC_JOBS:-2}"
"$build/bin/mdesc_descriptor_bench" --benchmark_repetitions=3 --benchmark_report_aggregates_only=true "$@"
