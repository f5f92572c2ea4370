// ROS 1 backends (docs/live.md): the kinova-ros arm (PoseVelocity at the loop rate on
// /<robot>_driver/in/cartesian_velocity, pose from out/tool_pose, fingers through
// in/cartesian_velocity_with_fingers) and the /spacenav/twist input, on ros_bridge (made by the
// ROS plugin, loaded here the first time).
#include <fmt/format.h>

#include <thread>

#include "backends.hpp"
#include "ros_plugin.hpp"

namespace mdesc::live::detail {
namespace {

using std::chrono::duration;

Clock::duration seconds_to_duration(double s) {
  return std::chrono::duration_cast<Clock::duration>(duration<double>(std::max(s, 0.0)));
}

class RosArm final : public Arm {
 public:
  RosArm(const RosPluginApi& plugin, std::shared_ptr<ros_bridge::Node> node, const RosArmOptions& o)
      : node_(node), link_(plugin.make_kinova_link(std::move(node), o.robot)), options_(o) {}

  ~RosArm() override { stop(); }

  /// Waits for the driver: subscribed to the commands, and a first tool_pose received.
  diag::Status connect() {
    const auto end = Clock::now() + seconds_to_duration(options_.connect_timeout);
    while (link_->command_subscribers() == 0 || !link_->pose().have) {
      node_->spin_once();
      if (Clock::now() >= end)
        return diag::failure(
            diag::DiagId::DeviceUnavailable,
            fmt::format("no kinova-ros driver answered within {} s ({}in/cartesian_velocity has "
                        "{} subscribers; {}out/tool_pose {})",
                        options_.connect_timeout, link_->prefix(), link_->command_subscribers(),
                        link_->prefix(), link_->pose().have ? "received" : "never received"));
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return {};
  }

  std::string describe() const override {
    return fmt::format("ros (kinova-ros {}, master {})", link_->prefix(), node_->master_uri());
  }

  void read(double, Clock::time_point now, ArmState& out) override {
    node_->spin_once();
    const ros_bridge::PoseReading p = link_->pose();
    out.pose.p_BE = {p.p[0], p.p[1], p.p[2]};
    out.pose.q_BE = Eigen::Quaterniond(p.q[3], p.q[0], p.q[1], p.q[2]);
    out.stamp = p.stamp;
    out.gripper_closure = link_->finger_closure();
    if (!node_->master_ok()) {
      out.link = ArmLink::kLost;
      out.detail = "the ROS master is gone";
    } else if (link_->pose_publishers() == 0 || link_->command_subscribers() == 0) {
      // The driver's TCP connections drop as soon as it dies.
      out.link = ArmLink::kLost;
      out.detail = "the kinova-ros driver is gone";
    } else if (!p.have) {
      out.link = ArmLink::kWaiting;
      out.detail = "no tool_pose yet";
    } else if (options_.pose_timeout > 0 &&
               now - p.stamp > seconds_to_duration(options_.pose_timeout)) {
      out.link = ArmLink::kLost;
      out.detail = fmt::format("no tool_pose for more than {} s", options_.pose_timeout);
    } else {
      out.link = ArmLink::kOk;
      out.detail.clear();
    }
  }

  void command(const Twist& v, double) override {
    const Twist safe = v.all_finite() ? v : Twist::zero();
    link_->publish(
        {safe.v_B.x(), safe.v_B.y(), safe.v_B.z(), safe.w_B.x(), safe.w_B.y(), safe.w_B.z()},
        Clock::now() < fingers_until_, finger_target_);
  }

  void gripper(GripperCommand c) override {
    // The driver moves the fingers only while PoseVelocityWithFingers keeps arriving.
    finger_target_ = c == GripperCommand::kClose ? options_.closed_percentage : 0.0;
    fingers_until_ = Clock::now() + seconds_to_duration(options_.finger_time);
  }

  void stop() override { link_->publish({}, false, 0); }

 private:
  std::shared_ptr<ros_bridge::Node> node_;
  std::unique_ptr<ros_bridge::KinovaLink> link_;
  RosArmOptions options_;
  double finger_target_ = 0;
  Clock::time_point fingers_until_{};
};

class RosInput final : public Input {
 public:
  RosInput(const RosPluginApi& plugin, std::shared_ptr<ros_bridge::Node> node,
           const RosInputOptions& o)
      : node_(node), listener_(plugin.make_twist_listener(std::move(node), o.topic)), options_(o) {}

  std::string describe() const override { return fmt::format("ros ({})", options_.topic); }

  void poll(Clock::time_point now, InputPoll& out) override {
    node_->spin_once();
    std::array<double, 6> n{};
    const bool fresh = listener_->take(n);
    if (fresh) {
      out.has_command = true;
      const bool finite =
          std::all_of(n.begin(), n.end(), [](double x) { return std::isfinite(x); });
      out.command = finite ? options_.shaping.shape(n) : Twist::zero();
      if (!finite) out.invalid = true;
    }
    // spacenav_node republishes about every 31 ms even while the knob is held still (its
    // static_count_threshold of 30 polls of 1 ms), so message silence means a lost publisher:
    // a killed one stays "connected" while roscpp retries it.
    if (fresh || out.last_heard == Clock::time_point{}) out.last_heard = now;
    if (listener_->publishers() == 0 && out.has_command) {
      // The publisher left: forget its last command, so a new one starts from rest.
      out.has_command = false;
      out.command = Twist::zero();
    }
  }

 private:
  std::shared_ptr<ros_bridge::Node> node_;
  std::unique_ptr<ros_bridge::TwistListener> listener_;
  RosInputOptions options_;
};

/// The plugin's node, started once a master answers within `timeout` s.
diag::Expected<std::shared_ptr<ros_bridge::Node>> node_of(const RosPluginApi& plugin,
                                                          double timeout) {
  return call_plugin(diag::DiagId::DeviceUnavailable,
                     [&plugin, timeout] { return plugin.acquire_node(timeout); });
}

}  // namespace

diag::Expected<std::unique_ptr<Arm>> make_ros_arm(const RosArmOptions& options) {
  const auto& plugin = load_ros_plugin();
  if (!plugin) return plugin.error();
  auto node = node_of(**plugin, options.connect_timeout);
  if (!node) return std::move(node).error();
  auto arm = std::make_unique<RosArm>(**plugin, std::move(*node), options);
  if (auto connected = arm->connect(); !connected) return std::move(connected).error();
  return std::unique_ptr<Arm>(std::move(arm));
}

diag::Expected<std::unique_ptr<Input>> make_ros_input(const RosInputOptions& options) {
  const auto& plugin = load_ros_plugin();
  if (!plugin) return plugin.error();
  auto node = node_of(**plugin, 5.0);
  if (!node) return std::move(node).error();
  return std::unique_ptr<Input>(std::make_unique<RosInput>(**plugin, std::move(*node), options));
}

}  // namespace mdesc::live::detail
