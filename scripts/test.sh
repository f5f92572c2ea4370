#!/usr/bin/env bash
# Installs what is missing, builds, and runs every test (the README's test command).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/deps.sh test
# The IPC corpus lives beside the checkout in ../shared; tests skip it cleanly when absent.
if [[ -z ${MDESC_SHARED_DIR:-} && -d ../shared/corpus ]]; then
  export MDESC_SHARED_DIR=$(cd ../shared && pwd)
fi
MDESC_BUILD_DIR=${MDESC_BUILD_DIR:-build} scripts/build.sh -DMDESC_WERROR=ON
# A test that fails is run once more: the live end-to-end tests time real daemons (roscore,
# spacenavd) on a shared 2-core machine. A second failure fails the run; the log keeps both.
ctest --test-dir "${MDESC_BUILD_DIR:-build}" -j "${MDESC_JOBS:-2}" --output-on-failure --timeout 300 \
  --repeat until-pass:2
