#pragma once
// Arms behind one interface (docs/live.md): sim (a kinematic JACO-like end effector, the default),
// ros[:ROBOT] (kinova-ros over ROS 1) and none (nothing is commanded; the pose is dead-reckoned
// from the commands so the recognizer still has a position).

#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "mdesc/diag/expected.hpp"
#include "mdesc/live/types.hpp"

namespace mdesc::live {

enum class ArmLink : std::uint8_t {
  kOk,       ///< the pose in ArmState is current
  kWaiting,  ///< connected, no pose received yet
  kLost,     ///< the arm, its driver or the ROS master went away
};

/// What the arm reports at the start of a cycle.
struct ArmState {
  ArmLink link = ArmLink::kWaiting;
  Pose pose;                   ///< last known end-effector pose in B
  Clock::time_point stamp{};   ///< when `pose` was received (the loop checks its age)
  double gripper_closure = 0;  ///< 0 open .. 1 closed
  std::string detail;          ///< why kLost / kWaiting
};

enum class GripperCommand : std::uint8_t { kClose, kOpen };

/// One arm. Not thread-safe; the loop calls it from its thread.
class Arm {
 public:
  virtual ~Arm() = default;
  virtual std::string describe() const = 0;
  /// Latest state, without blocking. `t` is the cycle time (s since the loop started).
  virtual void read(double t, Clock::time_point now, ArmState& out) = 0;
  /// Sends the velocity of this cycle; called exactly once per cycle, zero included.
  virtual void command(const Twist& velocity, double t) = 0;
  /// Starts closing or opening the gripper.
  virtual void gripper(GripperCommand command) = 0;
  /// Commands zero velocity, best effort and at once (shutdown, exceptions). Idempotent.
  virtual void stop() = 0;
};

/// The embedded kinematic arm: integrates the commanded velocity over the cycle's nominal time
/// step (deterministic for a given command sequence), inside a workspace box, with speed limits.
struct SimArmOptions {
  Pose start{Eigen::Vector3d(0.20, 0.00, 0.40), Eigen::Quaterniond::Identity()};
  /// Reachable positions of E in B (m); JACO2's reach is about 0.9 m.
  Eigen::AlignedBox3d workspace{Eigen::Vector3d(-0.9, -0.9, 0.0), Eigen::Vector3d(0.9, 0.9, 1.2)};
  double max_linear = 0.20;   ///< m/s (norm); faster commands are scaled down
  double max_angular = 0.60;  ///< rad/s (norm)
  double gripper_time = 1.0;  ///< s from open to closed
  bool bounded = true;        ///< false: no workspace, no limits (the `none` arm)
};

/// kinova-ros (ROS 1) driver of one robot.
struct RosArmOptions {
  std::string robot = "j2n6s300";  ///< topics under /<robot>_driver/
  double connect_timeout = 5.0;    ///< s to wait for the master and the driver at start
  /// s without a tool_pose (10 Hz from kinova-ros) before the driver counts as lost. A killed
  /// driver leaves no other trace on the subscriber side: roscpp keeps retrying its link.
  double pose_timeout = 0.25;
  /// Closure percentage sent with PoseVelocityWithFingers while the fingers move.
  double closed_percentage = 100.0;
  double finger_time = 2.0;  ///< s the finger command is kept up after grasp / release
};

struct ArmOptions {
  SimArmOptions sim;
  RosArmOptions ros;
};

/// --arm value: "sim", "ros", "ros:ROBOT" or "none".
struct ArmSpec {
  enum class Kind : std::uint8_t { kSim, kRos, kNone } kind = Kind::kSim;
  std::string robot;  ///< ROBOT of ros:ROBOT; empty = RosArmOptions::robot
};

/// Parses an --arm value; fails with MD0900 ("unknown arm 'jaco'; expected ...") otherwise.
diag::Expected<ArmSpec> parse_arm_spec(std::string_view text);

/// Opens an arm. `ros` fails (MD0903) when the master or the driver is not reachable within
/// RosArmOptions::connect_timeout, or when mdesc was built without ROS.
diag::Expected<std::unique_ptr<Arm>> open_arm(const ArmSpec& spec, const ArmOptions& options);

/// The simulated arm on its own (tests, benchmarks).
std::unique_ptr<Arm> make_sim_arm(const SimArmOptions& options);

}  // namespace mdesc::live
