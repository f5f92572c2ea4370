#pragma once
// Private to the live module: the roscpp side of the ROS backends behind plain types. It is
// compiled as C++17 (ros_bridge.cpp), because Debian's generated ROS message headers use
// std::allocator<void>::rebind, which C++20 removed; ros_parts.cpp (C++20) builds the Arm and
// Input on top of it. So this header holds only C++17 and no ROS types.

#include <array>
#include <chrono>
#include <memory>
#include <string>

namespace mdesc::live::detail::ros_bridge {

/// The process's one roscpp node (ros::init may run only once per process). Its callbacks
/// run when spin_once() is called, on the caller's thread; a watchdog thread checks the master
/// (a blocking XML-RPC call) so that master_ok() is instant.
class Node {
 public:
  /// Starts the node (or returns the running one) once a master answers within `timeout` s.
  static std::shared_ptr<Node> acquire(double timeout, std::string& error);
  ~Node();
  void spin_once();
  bool master_ok() const;
  std::string master_uri() const;

  struct Impl;
  Impl& impl() { return *impl_; }

 private:
  Node();
  std::unique_ptr<Impl> impl_;
};

/// Last tool_pose of the driver: p (m) and q (x, y, z, w) in the robot's base frame.
struct PoseReading {
  bool have = false;
  std::array<double, 3> p{};
  std::array<double, 4> q{0, 0, 0, 1};
  std::chrono::steady_clock::time_point stamp{};
};

/// The topics of one kinova-ros driver, /<robot>_driver/...
class KinovaLink {
 public:
  KinovaLink(std::shared_ptr<Node> node, const std::string& robot);
  ~KinovaLink();
  /// v = (vx, vy, vz, wx, wy, wz) in m/s and rad/s. With fingers: PoseVelocityWithFingers on
  /// in/cartesian_velocity_with_fingers; otherwise PoseVelocity on in/cartesian_velocity.
  void publish(const std::array<double, 6>& v, bool with_fingers, double closure_percentage);
  PoseReading pose() const;
  double finger_closure() const;  ///< 0 open .. 1 closed (finger1 / 6800)
  int command_subscribers() const;
  int pose_publishers() const;
  std::string prefix() const;  ///< "/j2n6s300_driver/"

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// A geometry_msgs/Twist subscription.
class TwistListener {
 public:
  TwistListener(std::shared_ptr<Node> node, const std::string& topic);
  ~TwistListener();
  /// The latest message since the last call: (linear x y z, angular x y z). False if none.
  bool take(std::array<double, 6>& out);
  int publishers() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace mdesc::live::detail::ros_bridge
