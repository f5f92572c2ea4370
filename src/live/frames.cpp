#include "mdesc/live/frames.hpp"

namespace mdesc::live {

Pose base_pose(const world::Manipulator& manipulator) {
  return {manipulator.p_WE, manipulator.q_WE};
}

trace::TraceRecord sample_record(const CycleInput& in) {
  trace::TraceRecord r;
  r.t = in.t;
  r.has_sample = true;
  r.position_W = in.pose.p_BE;  // W is B
  r.linear_W = in.velocity.v_B;
  r.angular_W = in.velocity.w_B;
  r.orientation_W = in.pose.q_BE;
  return r;
}

}  // namespace mdesc::live
