#pragma once
// Private to the live module: rosbag_storage behind plain types (C++17, no ROS types, for the
// reason given in ros_bridge.hpp). bag.cpp builds the public BagRecorder on top of it. The
// implementation is in the ROS plugin (ros_plugin.hpp), whose open_bag makes a BagWriter.

#include <array>
#include <cstdint>
#include <memory>
#include <string>

namespace mdesc::live::detail::bag_bridge {

/// Topic names and the frame id of the stamped messages.
struct Topics {
  std::string command;    ///< geometry_msgs/TwistStamped
  std::string velocity;   ///< kinova_msgs/PoseVelocity
  std::string pose;       ///< geometry_msgs/PoseStamped
  std::string intention;  ///< std_msgs/String
  std::string frame_id;   ///< header.frame_id of the stamped messages
};

/// One cycle in plain numbers: twists are (vx, vy, vz, wx, wy, wz) in m/s and rad/s.
struct CycleMessages {
  std::int64_t stamp_ns = 0;  ///< ns since the Unix epoch: bag time and header.stamp
  std::array<double, 6> command{};
  std::array<double, 6> velocity{};
  bool have_pose = false;
  std::array<double, 3> p{};            ///< m
  std::array<double, 4> q{0, 0, 0, 1};  ///< x, y, z, w
  std::string intention;
};

/// A bag being written. Its failures are exceptions (std::runtime_error, or rosbag_storage's
/// own), which bag.cpp turns into diag::Status: see ros_plugin.hpp.
class BagWriter {
 public:
  /// Closes the bag if close() was not called, ignoring errors.
  virtual ~BagWriter() = default;
  /// Writes the cycle's messages as one chunk and hands it to the kernel.
  virtual void write(const CycleMessages& m) = 0;
  /// Writes the index and closes the file; nothing once closed.
  virtual void close() = 0;
};

}  // namespace mdesc::live::detail::bag_bridge
