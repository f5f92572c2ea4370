#!/usr/bin/env bash
# Installs what is missing, builds, and runs every test (the README's test command).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/deps.sh test
# The IPC corpus lives beside the checkout in ../shared; tests skip it cleanly when absent.
if [[ -z ${MDESC_SHARED_DIR:-} && -d ../shared/corpus ]]; then
  export MDESC_SHARED_DIR=$(cd ../shared && pwd)
fi
# The tests are switched on explicitly: the cache of a build dir that scripts/demo.sh configured
# says MDESC_BUILD_TESTS=OFF, and ctest would then find nothing to run.
MDESC_BUILD_DIR=${MDESC_BUILD_DIR:-build} scripts/build.sh -DMDESC_WERROR=ON -DMDESC_BUILD_TESTS=ON
# Every test runs once: a failure is never retried away. --no-tests=error: a build without tests
# fails instead of passing with "No tests were found".
ctest --test-dir "${MDESC_BUILD_DIR:-build}" -j "${MDESC_JOBS:-2}" --output-on-failure --timeout 300 \
  --no-tests=error

# A second build runs the whole suite again under AddressSanitizer + UndefinedBehaviorSanitizer
# (LeakSanitizer included): every test, and every mdesc process the tests start, is instrumented.
# -O1 keeps the build and the run short. MDESC_SANITIZERS=off skips it (a quick local run).
if [[ ${MDESC_SANITIZERS:-on} != off ]]; then
  asan=${MDESC_ASAN_BUILD_DIR:-build-asan}
  MDESC_BUILD_DIR=$asan MDESC_BUILD_TYPE=RelWithDebInfo scripts/build.sh -DMDESC_WERROR=ON \
    -DMDESC_BUILD_TESTS=ON "-DMDESC_SANITIZE=address;undefined" -DMDESC_BUILD_BENCH=OFF "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g"
  supp=$PWD/tests/sanitizers
  ASAN_OPTIONS=detect_leaks=1:detect_stack_use_after_return=1:strict_init_order=1:check_initialization_order=1 \
  LSAN_OPTIONS=suppressions=$supp/lsan.supp:print_suppressions=0 \
  UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    ctest --test-dir "$asan" -j "${MDESC_JOBS:-2}" --output-on-failure --timeout 300 --no-tests=error
fi
