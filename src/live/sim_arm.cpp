// The embedded kinematic arm (sim) and the dead-reckoning `none` arm.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "mdesc/live/arm.hpp"
#include "mdesc/live/loop.hpp"

namespace mdesc::live {
namespace {

class SimArm final : public Arm {
 public:
  explicit SimArm(const SimArmOptions& o) : options_(o), pose_(o.start) { pose_.q_BE.normalize(); }

  std::string describe() const override {
    return options_.bounded ? "sim (kinematic JACO-like end effector)"
                            : "none (no arm; pose dead-reckoned from the commands)";
  }

  void read(double t, Clock::time_point now, ArmState& out) override {
    advance(t);
    out.link = ArmLink::kOk;
    out.pose = pose_;
    out.stamp = now;
    out.gripper_closure = closure_;
    out.detail.clear();
  }

  void command(const Twist& velocity, double t) override {
    advance(t);
    velocity_ = velocity.all_finite() ? velocity : Twist::zero();
    if (options_.bounded) clamp_twist(velocity_, options_.max_linear, options_.max_angular);
  }

  void gripper(GripperCommand c) override {
    if (options_.bounded) closing_ = c == GripperCommand::kClose ? 1 : -1;
  }

  void stop() override { velocity_ = Twist::zero(); }

 private:
  // Applies the velocity commanded at the previous cycle over [last_t_, t] (s): a first-order
  // hold, as the real driver does between two 100 Hz commands.
  void advance(double t) {
    const double dt = t - last_t_;
    if (!(dt > 0)) return;
    last_t_ = t;
    // p_BE += v_B dt (m); q_BE = exp(w_B dt) * q_BE, w_B in rad/s about base axes.
    Eigen::Vector3d p = pose_.p_BE + velocity_.v_B * dt;
    if (options_.bounded) {
      p = p.cwiseMax(options_.workspace.min()).cwiseMin(options_.workspace.max());
    }
    pose_.p_BE = p;
    const Eigen::Vector3d rot = velocity_.w_B * dt;
    const double angle = rot.norm();
    if (angle > 0) {
      pose_.q_BE = (Eigen::Quaterniond(Eigen::AngleAxisd(angle, rot / angle)) * pose_.q_BE);
      pose_.q_BE.normalize();
    }
    if (closing_ != 0 && options_.gripper_time > 0) {
      closure_ = std::clamp(closure_ + closing_ * dt / options_.gripper_time, 0.0, 1.0);
    } else if (closing_ != 0) {
      closure_ = closing_ > 0 ? 1.0 : 0.0;
    }
  }

  SimArmOptions options_;
  Pose pose_;
  Twist velocity_;
  double last_t_ = 0;
  double closure_ = 0;
  int closing_ = 0;  // +1 closing, -1 opening
};

}  // namespace

std::unique_ptr<Arm> make_sim_arm(const SimArmOptions& options) {
  return std::make_unique<SimArm>(options);
}

}  // namespace mdesc::live
