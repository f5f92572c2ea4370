#!/usr/bin/env bash
# The lint front end under ThreadSanitizer: builds the modules parse_and_check uses (syntax,
# sema, diag, source, descriptor) with -fsanitize=thread and a driver
# (tests/sanitizers/tsan_front_end.cpp) that lints each file beside the parser and on one
# thread and compares the findings. Runs it on a generated 3 MB domain (as is, with a late
# declaration, with errors), the bundled domains, every diagnostics case and, when
# MDESC_SHARED_DIR is set, the IPC corpus. Not part of scripts/test.sh (about a minute and a
# half on two cores); run it after changing src/sema/parallel_check.cpp or the parser.
#
# Usage: scripts/tsan.sh [OUT_DIR]   (default build-tsan)
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-build-tsan}
mkdir -p "$out/obj"
sources=(src/syntax/*.cpp src/sema/*.cpp src/diag/*.cpp src/source/*.cpp src/descriptor/*.cpp
         tests/sanitizers/tsan_front_end.cpp)
printf '%s\n' "${sources[@]}" | xargs -P "${MDESC_JOBS:-2}" -I{} sh -c \
  'g++ -std=c++20 -O1 -g -fsanitize=thread -DFMT_SHARED -Iinclude -Isrc/sema \
     -isystem /usr/include/eigen3 -c "$1" -o "$2/obj/$(echo "$1" | tr / _).o"' _ {} "$out"
g++ -fsanitize=thread "$out"/obj/*.o -lfmt -o "$out/tsan_front_end"

domain="$out/generated-motion-3mb.pddl"
python3 bench/gen_motion_domain.py --mb 3 --seed 1 "$domain"
python3 - "$domain" "$out" <<'PY'
import sys
text = open(sys.argv[1]).read()
end = text.rfind(')')
open(sys.argv[2] + '/late-declaration.pddl', 'w').write(text[:end] + '  (:constants c1 - g0)\n' + text[end:])
open(sys.argv[2] + '/with-errors.pddl', 'w').write(
    text.replace('(not (p1', '(not (q1').replace('direction-of ?x1', 'directoin-of ?x1'))
PY
files=("$domain" "$out/late-declaration.pddl" "$out/with-errors.pddl" domains/*.pddl)
mapfile -t -O ${#files[@]} files < <(find tests/diagnostics -name '*.pddl' | sort)
if [[ -n ${MDESC_SHARED_DIR:-} && -d $MDESC_SHARED_DIR/corpus/ipc ]]; then
  mapfile -t -O ${#files[@]} files < <(find "$MDESC_SHARED_DIR/corpus/ipc" -name '*.pddl' | sort)
fi
TSAN_OPTIONS="halt_on_error=1 ${TSAN_OPTIONS:-}" "$out/tsan_front_end" "${files[@]}"
