#!/usr/bin/env bash
# Diagnostics latency of `mdesc lsp` after an edit on a generated 50 KB motion domain
# (issue 15: within 20 ms of a change), in process: p50 and p99 of the time from the
# didChange to the publishDiagnostics, the debounce (--debounce-ms, 5 by default) not
# included. Also domains/kitchen.pddl.
#
# Usage: bench/lsp.sh
set -euo pipefail
cd "$(dirname "$0")/.."
build=${MDESC_BUILD_DIR:-build}
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build" --target mdesc_lsp_bench -j "${MDESC_JOBS:-2}" >/dev/null
domain="$build/bench/generated-motion-50kb.pddl"
mkdir -p "$(dirname "$domain")"
# 8 type groups and 40 kB of predicates and actions: 50,372 bytes, lint-clean.
python3 bench/gen_motion_domain.py --mb 0.040 --groups 8 --seed 1 "$domain"
echo "mdesc lsp: diagnostics after an edit ($(stat -c %s "$domain") bytes;" \
  "$(nproc) CPUs, load $(cut -d' ' -f1 /proc/loadavg))"
MDESC_BENCH_DOMAIN="$domain" "$build/bin/mdesc_lsp_bench"
echo
# The same edit through a real `mdesc lsp` process on pipes, debounce included.
cmake --build "$build" --target mdesc -j "${MDESC_JOBS:-2}" >/dev/null
python3 bench/lsp_latency.py "$build/bin/mdesc" "$domain" --runs 300
