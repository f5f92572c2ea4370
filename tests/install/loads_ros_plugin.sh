#!/usr/bin/env bash
# Sourced by install_test.sh and deb_test.sh: loads_ros_plugin MDESC SOURCE_DIR TMP fails the
# test unless that installed mdesc loads its ROS plugin. --record-bag into a missing directory
# then fails at rosbag's open, not at the plugin loader.
loads_ros_plugin() {
  local mdesc=$1 src=$2 tmp=$3
  if (unset MDESC_ROS_PLUGIN; "$mdesc" live "$src/domains/kitchen.pddl" "$src/examples/kitchen/kitchen.world.json" \
        --input "replay:$src/examples/kitchen/pick-sponge.trace.ndjson" --record-bag "$tmp/none/x.bag" \
        >/dev/null 2>"$tmp/bag.log"); then
    fail "$mdesc live --record-bag into a missing directory succeeded"
  fi
  grep -q "cannot write '$tmp/none/x.bag'" "$tmp/bag.log" || { cat "$tmp/bag.log"; fail "unexpected --record-bag error"; }
  if grep -q "ROS plugin" "$tmp/bag.log"; then
    cat "$tmp/bag.log"
    fail "$mdesc does not load its ROS plugin"
  fi
}
