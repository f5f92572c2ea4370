#!/bin/sh
# Regenerates the bundled study (examples/kitchen/study/*.trace.ndjson) and the demo trace
# (examples/kitchen/pick-sponge.trace.ndjson) with `mdesc simulate` and fixed seeds, so that
# anyone gets the same bytes. The tasks re-enact the paper's user study: pick and place the
# bottle, the cup and the sponge, pick the cup (a mug) from above, wipe the table with the
# sponge, pour from the bottle into the cup. Three synthetic operators differ in speed and
# noise: op1 careful, op2 the simulator's defaults, op3 hasty. They are models, not people.
#
# With --setting, the same tasks, operators and seeds with the behaviours that held-out
# joystick trials showed (man mdesc-simulate, "Realistic operator"), at 25 Hz like the
# trials' recordings and to keep the traces small:
#   base       none: the study at 25 Hz, to tell the rate's effect from the behaviours'
#   rest       a resting hand: 87 % of the samples after the first input are exactly 0
#   saturate   joystick-like commands, every axis at -full, 0 or +full
#   hesitate   half the grasps head for the closest similar object and back, twice more
#   shared     shared control: the arm moves itself (autonomy 0.6), sparse corrections
#   events     grasp / release events instead of the commits of pick and place
#   realistic  all of them, as people differ: op1 rests and hesitates on a SpaceMouse, op2
#              rests on a joystick and hesitates, op3 lets the assistance drive; all events
#   all        the study and the demo trace, then every setting above
# A setting's traces go to examples/kitchen/study-SETTING (STUDY_DIR instead, if given); with
# all, BASE_DIR/study, BASE_DIR/study-SETTING (BASE_DIR defaults to examples/kitchen). Only
# study/ and study-realistic/ are committed.
#
# SEED_OFFSET=N shifts every task's seeds: the same study with other draws of the operators
# (docs/recognition.md fits the default parameters on SEED_OFFSET=1000 and reports them on the
# committed seeds).
#
# Usage: examples/kitchen/make-study.sh [STUDY_DIR [DEMO_TRACE]]   (MDESC=path/to/mdesc)
#        examples/kitchen/make-study.sh --setting SETTING [STUDY_DIR]
#        examples/kitchen/make-study.sh --setting all [BASE_DIR]
set -eu
cd "$(dirname "$0")/../.."
mdesc=${MDESC:-build/bin/mdesc}
domain=domains/kitchen.pddl
world=examples/kitchen/kitchen.world.json
settings="base rest saturate hesitate shared events realistic"

operator() {  # the options of operator $1
  case $1 in
    1) echo "--max-speed 0.07 --noise 0.6" ;;
    2) echo "" ;;
    3) echo "--max-speed 0.14 --noise 1.6" ;;
  esac
}

realism() {  # the options setting $1 adds to operator $2 (none for the study itself)
  case $1 in
    study) echo "" ;;
    base) echo "--rate 25" ;;
    rest) echo "--rate 25 --rest-fraction 0.87" ;;
    saturate) echo "--rate 25 --saturate" ;;
    hesitate) echo "--rate 25 --hesitation 0.5 --hesitate-switches 2" ;;
    shared) echo "--rate 25 --autonomy 0.6 --correction-rate 0.3" ;;
    events) echo "--rate 25 --events" ;;
    realistic)
      case $2 in
        1) echo "--rate 25 --rest-fraction 0.88 --hesitation 0.5 --hesitate-switches 2 --events" ;;
        2) echo "--rate 25 --rest-fraction 0.87 --saturate --hesitation 0.4 --hesitate-switches 1 --events" ;;
        3) echo "--rate 25 --autonomy 0.6 --correction-rate 0.3 --events" ;;
      esac ;;
    *) echo "make-study.sh: unknown setting '$1' (expected: $settings all)" >&2; exit 2 ;;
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
  extra=$(realism "$setting" "$op")  # its own line: set -e stops at an unknown setting
  # shellcheck disable=SC2046,SC2086  # the operator's and the setting's options are words
  "$mdesc" simulate "$domain" "$world" "$@" --seed "$seed" $(operator "$op") $extra \
    -o "$out/$name-op$op.trace.ndjson"
}

# task NAME SEED_BASE ACTION...: the task once per operator, seeds SEED_BASE+1..+3
task() {
  name=$1 base=$2
  shift 2
  for op in 1 2 3; do simulate "$name" $((base + op + ${SEED_OFFSET:-0})) "$op" "$@"; done
}

study() {  # the tasks of setting $1 into directory $2
  setting=$1 out=$2
  realism "$setting" 1 >/dev/null
  mkdir -p "$out"
  task pick-place-bottle 100 "pick bottle1 table1 jaco" "place bottle1 table1 jaco"
  task pick-place-cup 200 "pick cup1 table1 jaco" "place cup1 table1 jaco"
  task pick-place-cup-above 300 "pick cup1 table1 jaco@above" "place cup1 table1 jaco"
  task pick-place-sponge 400 "pick sponge1 table1 jaco" "place sponge1 table1 jaco"
  task wipe 500 "pick sponge1 table1 jaco" "wipe sponge1 table1 jaco" "place sponge1 table1 jaco"
  task pour 600 "pick bottle1 table1 jaco" "pour bottle1 cup1 water1 jaco" "place bottle1 table1 jaco"
}

demo() {  # the demo trace into file $1
  "$mdesc" simulate "$domain" "$world" --action "pick sponge1 table1 jaco" \
    --action "place sponge1 table1 jaco" --seed 42 -o "$1"
}

if [ "${1:-}" = --setting ]; then
  [ $# -ge 2 ] || { echo "make-study.sh: --setting needs a name ($settings all)" >&2; exit 2; }
  if [ "$2" = all ]; then
    base_dir=${3:-examples/kitchen}
    study study "$base_dir/study"
    demo "$base_dir/pick-sponge.trace.ndjson"
    for s in $settings; do study "$s" "$base_dir/study-$s"; done
  else
    study "$2" "${3:-examples/kitchen/study-$2}"
  fi
  exit 0
fi
study study "${1:-examples/kitchen/study}"
demo "${2:-examples/kitchen/pick-sponge.trace.ndjson}"
