#!/usr/bin/env bash
# Installs the Debian 12 packages mdesc needs, by name, only when missing.
# Usage: scripts/deps.sh [build|test|live|fuzz]   (build < test = live; fuzz: build + clang)
set -euo pipefail
level=${1:-build}
pkgs=(cmake ninja-build g++ pkg-config libeigen3-dev libcli11-dev nlohmann-json3-dev libfmt-dev)
if [[ $level == test || $level == live ]]; then
  pkgs+=(libgtest-dev libgmock-dev googletest libbenchmark-dev ccache python3)
  # Live mode (docs/live.md): libspnav and a real spacenavd, ROS 1 (roscpp, roscore, gencpp for the
  # kinova_msgs headers, rostopic). The test level has them so that CI runs the end-to-end
  # tests; about 25 s to install on a fresh Debian 12.
  pkgs+=(spacenavd libspnav-dev libx11-dev ros-core libroscpp-dev libgeometry-msgs-dev
         python3-gencpp python3-rospy python3-geometry-msgs)
  # Bag recording (live --record-bag) links rosbag_storage; its tests read the bags back with
  # the rosbag command and python module.
  pkgs+=(librosbag-storage-dev python3-rosbag)
  # The docs tests run the completion scripts in each shell and render the man pages.
  pkgs+=(bash zsh fish groff-base)
  # The style test (tests/docs/style_test.cpp) runs Debian's clang-format over the sources.
  pkgs+=(clang-format)
  # The package test (tests/install) builds the .deb with CPack, which runs dpkg-shlibdeps.
  pkgs+=(dpkg-dev file)
  # The language server's end-to-end test (tests/lsp/neovim_test.cpp) drives it from
  # Neovim's built-in LSP client, headless.
  pkgs+=(neovim)
fi
if [[ $level == fuzz ]]; then
  # fuzz/run.sh: libFuzzer comes with clang's runtime libraries.
  pkgs+=(clang-14 libclang-rt-14-dev)
fi
if [[ -n ${MDESC_EXTRA_PACKAGES:-} ]]; then
  read -r -a extra <<<"$MDESC_EXTRA_PACKAGES"
  pkgs+=("${extra[@]}")
fi
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "mdesc: installing ${missing[*]}" >&2
  sudo_cmd=()
  [[ $(id -u) -ne 0 ]] && sudo_cmd=(sudo)
  "${sudo_cmd[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y --no-install-recommends "${missing[@]}"
fi
