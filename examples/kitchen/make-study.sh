#!/bin/sh
# Regenerates the bundled study (examples/kitchen/study/*.trace.ndjson) and the demo trace
# (examples/kitchen/pick-sponge.trace.ndjson) with `mdesc simulate` and fixed seeds, so that
# anyone gets the same bytes. The tasks re-enact the paper's user study: pick and place the
# bottle, the cup and the sponge, pick the cup (a mug) from above, wipe the table with the
# sponge, pour from the bottle into the cup. Three synthetic operators differ in speed and
# noise: op1 careful, op2 the simulator's defaults, op3 hasty. They are models, not people.
#
# Usage: examples/kitchen/make-study.sh [STUDY_DIR [DEMO_TRACE]]   (MDESC=path/to/mdesc)
set -eu
cd "$(dirname "$0")/../.."
mdesc=${MDESC:-build/bin/mdesc}
out=${1:-examples/kitchen/study}
demo=${2:-examples/kitchen/pick-sponge.trace.ndjson}
domain=domains/kitchen.pddl
world=examples/kitchen/kitchen.world.json
mkdir -p "$out"

operator() {  # the options of operator $1
  case $1 in
    1) echo "--max-speed 0.07 --noise 0.6" ;;
    2) echo "" ;;
    3) echo "--max-speed 0.14 --noise 1.6" ;;
  esac
}

# simulate NAME SEED OPERATOR ACTION... (an ACTION may end in @above or @side: its grasp's style)
simulate() {
  name=$1 seed=$2 op=$3
  shift 3
  n=$#
  for a in "$@"; do  # the word list is expanded once: appending below does not extend it
    case $a in
      *@*) set -- "$@" --action "${a%@*}" --style "${a#*@}" ;;
      *) set -- "$@" --action "$a" --style auto ;;
    esac
  done
  shift "$n"
  # shellcheck disable=SC2046  # the operator's options are words
  "$mdesc" simulate "$domain" "$world" "$@" --seed "$seed" $(operator "$op") \
    -o "$out/$name-op$op.trace.ndjson"
}

# task NAME SEED_BASE ACTION...: the task once per operator, seeds SEED_BASE+1..+3
task() {
  name=$1 base=$2
  shift 2
  for op in 1 2 3; do simulate "$name" $((base + op)) "$op" "$@"; done
}

task pick-place-bottle 100 "pick bottle1 table1 jaco" "place bottle1 table1 jaco"
task pick-place-cup 200 "pick cup1 table1 jaco" "place cup1 table1 jaco"
task pick-place-cup-above 300 "pick cup1 table1 jaco@above" "place cup1 table1 jaco"
task pick-place-sponge 400 "pick sponge1 table1 jaco" "place sponge1 table1 jaco"
task wipe 500 "pick sponge1 table1 jaco" "wipe sponge1 table1 jaco" "place sponge1 table1 jaco"
task pour 600 "pick bottle1 table1 jaco" "pour bottle1 cup1 water1 jaco" "place bottle1 table1 jaco"

"$mdesc" simulate "$domain" "$world" --action "pick sponge1 table1 jaco" \
  --action "place sponge1 table1 jaco" --seed 42 -o "$demo"
