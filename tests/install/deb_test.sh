#!/usr/bin/env bash
# ctest Package.DebInstallsIntoATempRootAndRuns: CPack's .deb, installed with dpkg -i into a
# temporary root (dpkg --root, with a copy of this machine's package database so that the
# dependencies count as installed) and run from there; the machine itself is not changed.
# Usage: deb_test.sh BUILD_DIR
set -euo pipefail
build=$1
tmp=$(mktemp -d /tmp/mdesc-deb-test.XXXXXX)
trap 'rm -rf "$tmp"' EXIT
. "$(dirname "$0")/loads_ros_plugin.sh"
fail() { echo "deb test: $*" >&2; exit 1; }

(cd "$build" && cpack -G DEB -B "$tmp/out" >"$tmp/cpack.log" 2>&1) || { cat "$tmp/cpack.log"; fail "cpack failed"; }
deb=$(ls "$tmp"/out/*.deb)
[[ $(wc -l <<<"$deb") == 1 ]] || fail "expected one .deb, got: $deb"

[[ $(dpkg-deb -f "$deb" Package) == mdesc ]] || fail "package name"
depends=$(dpkg-deb -f "$deb" Depends)
for lib in libc6 libstdc++6 libfmt9; do
  [[ ", $depends," == *", $lib "* || ", $depends," == *", $lib,"* ]] || fail "Depends lacks $lib: $depends"
done
contents=$(dpkg-deb -c "$deb")
for f in ./usr/bin/mdesc ./usr/share/man/man1/mdesc.1 ./usr/share/bash-completion/completions/mdesc \
         ./usr/share/zsh/vendor-completions/_mdesc ./usr/share/fish/vendor_completions.d/mdesc.fish \
         ./usr/share/mdesc/schemas/world.schema.json ./usr/include/mdesc/source/source.hpp \
         ./usr/lib/cmake/mdesc/mdescConfig.cmake; do
  grep -qF " $f" <<<"$contents" || fail "the package lacks $f"
done
ros_plugin=
if [[ -f $build/lib/mdesc/libmdesc_ros.so ]]; then
  ros_plugin=./usr/lib/mdesc/libmdesc_ros.so
  grep -qF " $ros_plugin" <<<"$contents" || fail "the package lacks $ros_plugin (the ROS plugin)"
fi

# dpkg -i into a root of its own: its database starts as a copy of this machine's.
root=$tmp/root
mkdir -p "$root/var/lib/dpkg/updates" "$root/var/lib/dpkg/info" "$root/var/lib/dpkg/triggers"
cp /var/lib/dpkg/status "$root/var/lib/dpkg/status"
: >"$root/var/lib/dpkg/available"
dpkg --root="$root" --force-script-chrootless --log=/dev/null -i "$deb" >"$tmp/dpkg.log" 2>&1 \
  || { cat "$tmp/dpkg.log"; fail "dpkg -i failed (unmet Depends?)"; }
dpkg-query --admindir="$root/var/lib/dpkg" -W -f='${Status}\n' mdesc | grep -q "install ok installed" \
  || fail "dpkg does not list mdesc as installed in the temporary root"
version=$("$root/usr/bin/mdesc" --version)
[[ $version == "mdesc $(dpkg-deb -f "$deb" Version)" ]] || fail "mdesc --version printed '$version'"
"$root/usr/bin/mdesc" lint "$(dirname "$0")/../../domains/kitchen.pddl" 2>"$tmp/lint.log" \
  || { cat "$tmp/lint.log"; fail "the installed mdesc cannot lint the kitchen domain"; }
# The packaged mdesc loads the packaged ROS plugin: --record-bag into a missing directory fails
# at rosbag's open, not at the loader.
if [[ -n $ros_plugin ]]; then
  loads_ros_plugin "$root/usr/bin/mdesc" "$(dirname "$0")/../.." "$tmp"
fi
dpkg --root="$root" --force-script-chrootless --log=/dev/null -r mdesc >"$tmp/remove.log" 2>&1 \
  || { cat "$tmp/remove.log"; fail "dpkg -r failed"; }
[[ ! -e $root/usr/bin/mdesc ]] || fail "dpkg -r left usr/bin/mdesc behind"
[[ -z $ros_plugin || ! -e $root/$ros_plugin ]] || fail "dpkg -r left $ros_plugin behind"
echo "deb test: $(basename "$deb") ($(du -k "$deb" | cut -f1) KiB) installs, runs ($version) and removes; Depends: $depends"
