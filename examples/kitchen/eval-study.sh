#!/bin/sh
# The README's "How well does it recognize?" table: the three recognizers side by side on the
# bundled study (examples/kitchen/make-study.sh made it). Extra arguments go to mdesc eval,
# e.g. --format json, or --recognizer bayes --param beta=4,8,16 for a sweep (a --recognizer
# of the caller replaces 'all'). STUDY=DIR evaluates another study instead, e.g. the realistic
# one (examples/kitchen/study-realistic) or one setting of make-study.sh --setting.
#
# Usage: examples/kitchen/eval-study.sh [EVAL_OPTION...]   (MDESC=path/to/mdesc, STUDY=DIR)
set -eu
cd "$(dirname "$0")/../.."
mdesc=${MDESC:-build/bin/mdesc}
study=${STUDY:-examples/kitchen/study}
recognizer="--recognizer all"
for a in "$@"; do
  case $a in --recognizer*) recognizer="" ;; esac  # the caller chose one
done
# shellcheck disable=SC2086  # $recognizer is zero or two words
exec "$mdesc" eval domains/kitchen.pddl examples/kitchen/kitchen.world.json \
  "$study"/*.trace.ndjson $recognizer "$@"
