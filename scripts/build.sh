#!/usr/bin/env bash
# Configures and builds mdesc into ${MDESC_BUILD_DIR:-build} (Release, Ninja, ccache if present).
set -euo pipefail
cd "$(dirname "$0")/.."
build=${MDESC_BUILD_DIR:-build}
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
export CCACHE_BASEDIR=${CCACHE_BASEDIR:-$PWD}
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=${MDESC_BUILD_TYPE:-Release} "${launcher[@]}" "$@" >/dev/null
cmake --build "$build" -j "${MDESC_JOBS:-2}"
