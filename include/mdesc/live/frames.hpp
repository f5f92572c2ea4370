#pragma once
// How live mode's frames meet those of the world and of traces: the world frame W (of the world
// file and of every trace) is the robot base frame B (docs/live.md). The arm starts at the
// world's manipulator pose, and each cycle's pose and commanded velocity in B are the trace
// sample's in W.

#include "mdesc/live/types.hpp"
#include "mdesc/trace/record.hpp"
#include "mdesc/world/world.hpp"

namespace mdesc::live {

/// The arm's pose in B for the world's manipulator pose in W.
Pose base_pose(const world::Manipulator& manipulator);

/// The trace sample of a cycle: t, and the pose and commanded velocity as position, linear and
/// angular velocity and orientation in W (no dt, no objects).
trace::TraceRecord sample_record(const CycleInput& in);

}  // namespace mdesc::live
