#pragma once
// Private to the live module: the roscpp side of the ROS backends behind plain types. It is
// compiled as C++17 (ros_bridge.cpp), because Debian's generated ROS message headers use
// std::allocator<void>::rebind, which C++20 removed; ros_parts.cpp (C++20) builds the Arm and
// Input on top of it. So this header holds only C++17 and no ROS types.
//
// The implementations live in the ROS plugin (libmdesc_ros.so, see ros_plugin.hpp), loaded
// only when a ROS option is used: these are interfaces, made by the plugin's factories.

#include <array>
#include <chrono>
#include <memory>
#include <string>

namespace mdesc::live::detail::ros_bridge {

/// The process's one roscpp node (ros::init may run only once per process). Its callbacks
/// run when spin_once() is called, on the caller's thread; a watchdog thread checks the master
/// (a blocking XML-RPC call) so that master_ok() is instant. Made by the plugin's acquire_node.
class Node {
 public:
  virtual ~Node() = default;
  virtual void spin_once() = 0;
  virtual bool master_ok() const = 0;
  virtual std::string master_uri() const = 0;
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
  virtual ~KinovaLink() = default;
  /// v = (vx, vy, vz, wx, wy, wz) in m/s and rad/s. With fingers: PoseVelocityWithFingers on
  /// in/cartesian_velocity_with_fingers; otherwise PoseVelocity on in/cartesian_velocity.
  virtual void publish(const std::array<double, 6>& v, bool with_fingers,
                       double closure_percentage) = 0;
  virtual PoseReading pose() const = 0;
  virtual double finger_closure() const = 0;  ///< 0 open .. 1 closed (finger1 / 6800)
  virtual int command_subscribers() const = 0;
  virtual int pose_publishers() const = 0;
  virtual std::string prefix() const = 0;  ///< "/j2n6s300_driver/"
};

/// A geometry_msgs/Twist subscription.
class TwistListener {
 public:
  virtual ~TwistListener() = default;
  /// The latest message since the last call: (linear x y z, angular x y z). False if none.
  virtual bool take(std::array<double, 6>& out) = 0;
  virtual int publishers() const = 0;
};

}  // namespace mdesc::live::detail::ros_bridge
