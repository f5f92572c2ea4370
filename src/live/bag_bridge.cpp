// rosbag_storage side of bag recording (C++17: see bag_bridge.hpp), in the ROS plugin.
#include "bag_bridge.hpp"

#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/TwistStamped.h>
#include <kinova_msgs/PoseVelocity.h>
#include <rosbag/bag.h>
#include <std_msgs/String.h>

#include <cstdint>
#include <cstdio>
#include <exception>
#include <limits>
#include <stdexcept>

#include "ros_plugin.hpp"

namespace mdesc::live::detail::bag_bridge {

namespace {

class RosbagWriter final : public BagWriter {
 public:
  explicit RosbagWriter(const Topics& topics) : topics_(topics) {}
  ~RosbagWriter() override {
    try {
      close();
    } catch (const std::exception&) {  // NOLINT(bugprone-empty-catch)
      // A destructor ignores what closing says (bag_bridge.hpp).
    }
  }

  void open(const std::string& path) {
    bag_.open(path, rosbag::bagmode::Write);
    open_ = true;
  }

  void write(const CycleMessages& m) override;
  void close() override;

 private:
  rosbag::Bag bag_;
  Topics topics_;
  bool open_ = false;
};

}  // namespace

std::unique_ptr<BagWriter> open_bag(const std::string& path, const Topics& topics) {
  auto w = std::make_unique<RosbagWriter>(topics);
  w->open(path);
  return w;
}

namespace {

template <class Twist>
void fill_twist(Twist& t, const std::array<double, 6>& v) {
  t.linear.x = v[0];
  t.linear.y = v[1];
  t.linear.z = v[2];
  t.angular.x = v[3];
  t.angular.y = v[4];
  t.angular.z = v[5];
}

}  // namespace

void RosbagWriter::write(const CycleMessages& m) {
  if (!open_) throw std::runtime_error("the bag is closed");
  ros::Time stamp;
  stamp.fromNSec(static_cast<std::uint64_t>(m.stamp_ns));
  // One chunk per cycle: the chunk closes (and its index records are written) once its size
  // passes the threshold, so the threshold drops to 0 for the cycle's last message only.
  bag_.setChunkThreshold(std::numeric_limits<std::uint32_t>::max());

  geometry_msgs::TwistStamped command;
  command.header.stamp = stamp;
  command.header.frame_id = topics_.frame_id;
  fill_twist(command.twist, m.command);
  bag_.write(topics_.command, stamp, command);

  kinova_msgs::PoseVelocity velocity;
  velocity.twist_linear_x = static_cast<float>(m.velocity[0]);
  velocity.twist_linear_y = static_cast<float>(m.velocity[1]);
  velocity.twist_linear_z = static_cast<float>(m.velocity[2]);
  velocity.twist_angular_x = static_cast<float>(m.velocity[3]);
  velocity.twist_angular_y = static_cast<float>(m.velocity[4]);
  velocity.twist_angular_z = static_cast<float>(m.velocity[5]);
  bag_.write(topics_.velocity, stamp, velocity);

  if (m.have_pose) {
    geometry_msgs::PoseStamped pose;
    pose.header.stamp = stamp;
    pose.header.frame_id = topics_.frame_id;
    pose.pose.position.x = m.p[0];
    pose.pose.position.y = m.p[1];
    pose.pose.position.z = m.p[2];
    pose.pose.orientation.x = m.q[0];
    pose.pose.orientation.y = m.q[1];
    pose.pose.orientation.z = m.q[2];
    pose.pose.orientation.w = m.q[3];
    bag_.write(topics_.pose, stamp, pose);
  }

  bag_.setChunkThreshold(0);
  std_msgs::String intention;
  intention.data = m.intention;
  bag_.write(topics_.intention, stamp, intention);
  // rosbag_storage writes through a stdio FILE* that it never flushes and does not expose:
  // flushing every output stream hands the closed chunk to the kernel, so a kill loses at most
  // this cycle and `rosbag reindex` recovers the rest. (The result says nothing about the bag
  // alone: a closed stdout fails it too, and is handled where stdout is written.)
  std::fflush(nullptr);
}

void RosbagWriter::close() {
  if (!open_) return;
  open_ = false;
  bag_.close();
}

}  // namespace mdesc::live::detail::bag_bridge
