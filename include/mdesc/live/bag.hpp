#pragma once
// Records every cycle as a ROS 1 bag (format 2.0, written by rosbag_storage) in builds with
// ROS: per cycle the operator's command, the velocity sent to the arm, the end-effector pose
// and the intention, stamped with the cycle's time. Each cycle is one chunk handed to the
// kernel before the next cycle, so a killed run leaves a bag that `rosbag reindex` repairs,
// short of at most the cycle being written.
//
// Example:
//   auto bag = live::BagRecorder::open("run.bag", {.robot = "j2n6s300"});
//   if (!bag) return fail(bag.error());
//   (*bag)->record(cycle, R"({"t":0,"intention":null})");  // per cycle, from a CycleSink
//   (*bag)->close();                                         // writes the index

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

#include "mdesc/diag/expected.hpp"
#include "mdesc/live/loop.hpp"

namespace mdesc::live {

struct BagOptions {
  std::string robot = "j2n6s300";  ///< kinova-ros names: /<robot>_driver/..., <robot>_link_base
  std::string prefix = "/mdesc/";  ///< namespace of the command and intention topics
};

/// The topics a recording writes, and the frame of its stamped messages.
struct BagTopics {
  std::string command;    ///< geometry_msgs/TwistStamped: the operator's command (before clamps)
  std::string velocity;   ///< kinova_msgs/PoseVelocity: the velocity sent to the arm
  std::string pose;       ///< geometry_msgs/PoseStamped: the end-effector pose (when known)
  std::string intention;  ///< std_msgs/String: the cycle's intention line (JSON)
  std::string frame_id;   ///< the arm's base frame, B
};
BagTopics bag_topics(const BagOptions& options);

/// True when this build can write bags (ROS 1 and rosbag_storage were found).
bool built_with_rosbag();

class BagRecorder {
 public:
  /// Creates (truncates) `path`. Fails when it cannot be written (MD0901), or when this build
  /// has no rosbag_storage or the ROS plugin does not load (MD0903).
  static diag::Expected<std::unique_ptr<BagRecorder>> open(const std::string& path,
                                                           const BagOptions& options);
  ~BagRecorder();

  /// Records one cycle: command, velocity and intention always, the pose when it is known.
  /// Every message is stamped (bag time and header.stamp) with the Unix time of the first
  /// recorded cycle plus the cycle's t minus that cycle's t: nominal times, one period apart.
  /// Fails (MD0901) when the bag cannot be written; once it has, every later call fails so.
  diag::Status record(const CycleRecord& cycle, std::string_view intention_line);
  /// Writes the index; later record() calls fail. Fails (MD0901) when the index cannot be
  /// written. The destructor closes too.
  diag::Status close();
  /// Cycles recorded so far.
  std::uint64_t cycles() const { return cycles_; }

 private:
  struct Impl;
  explicit BagRecorder(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
  diag::Status written_;  ///< the first failure of record()
  std::uint64_t cycles_ = 0;
};

}  // namespace mdesc::live
