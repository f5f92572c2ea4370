#!/usr/bin/env bash
# The main job on the bundled kitchen example: installs what is missing, builds, then
# checks the domain and world, lists what the arm can do, and scores a recorded trace.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/deps.sh build
MDESC_BUILD_DIR=${MDESC_BUILD_DIR:-build} scripts/build.sh -DMDESC_BUILD_TESTS=OFF -DMDESC_BUILD_BENCH=OFF
mdesc=${MDESC_BUILD_DIR:-build}/bin/mdesc
ex=examples/kitchen
step() { printf '\n\033[1m$ %s\033[0m\n' "$*" >&2; "$@"; }
step "$mdesc" lint domains/kitchen.pddl --world "$ex/kitchen.world.json"
step "$mdesc" ground domains/kitchen.pddl "$ex/kitchen.world.json"
step "$mdesc" score domains/kitchen.pddl "$ex/kitchen.world.json" "$ex/pick-sponge.trace.ndjson" --summary
