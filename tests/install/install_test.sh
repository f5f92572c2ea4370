#!/usr/bin/env bash
# ctest Install.PrefixHasEveryPartAndAConsumerBuilds: installs the build into a temporary
# prefix, checks that every part is where its tool looks for it, and builds and runs a small
# consumer project (tests/install/consumer) against it with find_package(mdesc).
# Usage: install_test.sh BUILD_DIR SOURCE_DIR CXX_COMPILER
set -euo pipefail
build=$1 src=$2 cxx=$3
tmp=$(mktemp -d /tmp/mdesc-install-test.XXXXXX)
trap 'rm -rf "$tmp"' EXIT
prefix=$tmp/prefix
. "$(dirname "$0")/loads_ros_plugin.sh"
fail() { echo "install test: $*" >&2; exit 1; }

cmake --install "$build" --prefix "$prefix" >"$tmp/install.log" || { cat "$tmp/install.log"; fail "cmake --install failed"; }

for f in bin/mdesc share/man/man1/mdesc.1 share/man/man1/mdesc-lint.1 share/man/man7/mdesc-descriptors.7 \
         share/bash-completion/completions/mdesc share/zsh/vendor-completions/_mdesc \
         share/fish/vendor_completions.d/mdesc.fish share/mdesc/schemas/world.schema.json \
         share/mdesc/schemas/trace.schema.json include/mdesc/syntax/parser.hpp \
         include/mdesc/diag/diagnostics.def lib/cmake/mdesc/mdescConfig.cmake \
         lib/cmake/mdesc/mdescConfigVersion.cmake lib/cmake/mdesc/mdescTargets.cmake \
         lib/libmdesc_source.a lib/libmdesc_sema.a; do
  [[ -f $prefix/$f ]] || fail "missing $f"
done
# Every man page and schema of the source tree is installed.
for page in "$src"/man/*.[1-9]; do
  sec=${page##*.}
  [[ -f $prefix/share/man/man$sec/$(basename "$page") ]] || fail "man page $(basename "$page") not installed"
done
for schema in "$src"/schemas/*.schema.json; do
  cmp -s "$schema" "$prefix/share/mdesc/schemas/$(basename "$schema")" || fail "schema $(basename "$schema") differs"
done
# The package must not point back into the build or source tree.
if grep -rlF -e "$build" -e "$src/" "$prefix/lib/cmake/mdesc"; then
  fail "the CMake package refers to the build or source tree"
fi

version=$("$prefix/bin/mdesc" --version)
[[ $version == "mdesc "* ]] || fail "mdesc --version printed '$version'"

# A ROS build installs its plugin where the installed mdesc looks (lib/mdesc/), and that mdesc
# loads it: --record-bag into a missing directory fails at rosbag's open, not at the loader.
if [[ -f $build/lib/mdesc/libmdesc_ros.so ]]; then
  [[ -f $prefix/lib/mdesc/libmdesc_ros.so ]] || fail "missing lib/mdesc/libmdesc_ros.so (the ROS plugin)"
  loads_ros_plugin "$prefix/bin/mdesc" "$src" "$tmp"
fi

# A consumer project, configured only with the prefix.
cmake -S "$src/tests/install/consumer" -B "$tmp/consumer" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_PREFIX_PATH="$prefix" >"$tmp/configure.log" 2>&1 \
  || { cat "$tmp/configure.log"; fail "the consumer does not configure against the install"; }
cmake --build "$tmp/consumer" >"$tmp/build.log" 2>&1 || { cat "$tmp/build.log"; fail "the consumer does not build"; }
out=$("$tmp/consumer/consumer" "$src/domains/kitchen.pddl")
actions=$(grep -c '(:action ' "$src/domains/kitchen.pddl")
expected="kitchen: $actions actions, 6 predicates, 0 errors"
[[ $out == "$expected" ]] || fail "consumer printed '$out', expected '$expected'"

# A version the package does not claim is refused (0.x: only the same minor version fits).
mkdir -p "$tmp/v9"
printf 'cmake_minimum_required(VERSION 3.25)\nproject(v9 LANGUAGES CXX)\nfind_package(mdesc 9.0 REQUIRED)\n' \
  >"$tmp/v9/CMakeLists.txt"
if cmake -S "$tmp/v9" -B "$tmp/v9/build" -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_PREFIX_PATH="$prefix" \
     >"$tmp/v9.log" 2>&1; then
  fail "find_package(mdesc 9.0) accepted $version"
fi
echo "install test: every part installed; consumer: $out"
