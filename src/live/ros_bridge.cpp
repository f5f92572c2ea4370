// roscpp side of the ROS backends (C++17: see ros_bridge.hpp), in the ROS plugin.
#include "ros_bridge.hpp"

#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/Twist.h>
#include <kinova_msgs/FingerPosition.h>
#include <kinova_msgs/PoseVelocity.h>
#include <kinova_msgs/PoseVelocityWithFingers.h>
#include <ros/callback_queue.h>
#include <ros/ros.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "ros_plugin.hpp"

namespace mdesc::live::detail::ros_bridge {

namespace {

class RosNode final : public Node {
 public:
  RosNode() : nh_(std::make_unique<ros::NodeHandle>()) {
    nh_->setCallbackQueue(&queue_);
    watchdog_ = std::thread([this] {
      while (!done_) {
        master_ok_ = ros::master::check() && ros::ok();
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
      }
    });
  }

  ~RosNode() override {
    done_ = true;
    if (watchdog_.joinable()) watchdog_.join();
    nh_.reset();
    ros::shutdown();
  }

  void spin_once() override { queue_.callAvailable(ros::WallDuration(0)); }
  bool master_ok() const override { return master_ok_.load(); }
  std::string master_uri() const override { return ros::master::getURI(); }
  ros::NodeHandle& handle() { return *nh_; }

 private:
  ros::CallbackQueue queue_;
  std::unique_ptr<ros::NodeHandle> nh_;
  std::atomic<bool> master_ok_{true}, done_{false};
  std::thread watchdog_;
};

/// Every Node comes from acquire_node, so it is a RosNode.
ros::NodeHandle& handle_of(Node& node) { return static_cast<RosNode&>(node).handle(); }

}  // namespace

std::shared_ptr<Node> acquire_node(double timeout) {
  static std::mutex mu;
  static std::weak_ptr<Node> current;
  static bool initialised = false;
  std::lock_guard<std::mutex> lock(mu);
  if (auto s = current.lock()) return s;
  if (initialised)
    throw std::runtime_error(
        "the ROS node of this process was shut down; it cannot be started again");
  int argc = 0;
  // mdesc handles SIGINT itself (it stops the arm first); nothing is logged over /rosout.
  ros::init(argc, nullptr, "mdesc_live",
            ros::init_options::NoSigintHandler | ros::init_options::AnonymousName |
                ros::init_options::NoRosout);
  initialised = true;
  // Calls to a vanished master fail after this instead of retrying for ever.
  ros::master::setRetryTimeout(ros::WallDuration(0.5));
  const auto end = std::chrono::steady_clock::now() +
                   std::chrono::milliseconds(static_cast<long>(std::max(timeout, 0.0) * 1000));
  while (!ros::master::check()) {
    if (std::chrono::steady_clock::now() >= end)
      throw std::runtime_error("no ROS master at " + ros::master::getURI() +
                               " (is roscore running? see ROS_MASTER_URI)");
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  auto node = std::make_shared<RosNode>();
  current = node;
  return node;
}

namespace {

template <class Msg>
void fill(Msg& m, const std::array<double, 6>& v) {
  m.twist_linear_x = static_cast<float>(v[0]);
  m.twist_linear_y = static_cast<float>(v[1]);
  m.twist_linear_z = static_cast<float>(v[2]);
  m.twist_angular_x = static_cast<float>(v[3]);
  m.twist_angular_y = static_cast<float>(v[4]);
  m.twist_angular_z = static_cast<float>(v[5]);
}

class RosKinovaLink final : public KinovaLink {
 public:
  RosKinovaLink(std::shared_ptr<Node> node, const std::string& robot)
      : node_(std::move(node)), prefix_("/" + robot + "_driver/") {
    ros::NodeHandle& nh = handle_of(*node_);
    // Queue of 1: a late command is replaced, never queued (the driver would keep moving).
    velocity_ = nh.advertise<kinova_msgs::PoseVelocity>(prefix_ + "in/cartesian_velocity", 1);
    velocity_fingers_ = nh.advertise<kinova_msgs::PoseVelocityWithFingers>(
        prefix_ + "in/cartesian_velocity_with_fingers", 1);
    pose_sub_ = nh.subscribe(prefix_ + "out/tool_pose", 1, &RosKinovaLink::on_pose, this,
                             ros::TransportHints().tcpNoDelay());
    fingers_sub_ =
        nh.subscribe(prefix_ + "out/finger_position", 1, &RosKinovaLink::on_fingers, this);
  }

  void publish(const std::array<double, 6>& v, bool with_fingers,
               double closure_percentage) override {
    if (with_fingers) {
      kinova_msgs::PoseVelocityWithFingers m;
      fill(m, v);
      m.fingers_closure_percentage = static_cast<float>(closure_percentage);
      velocity_fingers_.publish(m);
    } else {
      kinova_msgs::PoseVelocity m;
      fill(m, v);
      velocity_.publish(m);
    }
  }

  PoseReading pose() const override { return pose_; }
  double finger_closure() const override { return closure_; }
  int command_subscribers() const override {
    return static_cast<int>(velocity_.getNumSubscribers());
  }
  int pose_publishers() const override { return static_cast<int>(pose_sub_.getNumPublishers()); }
  std::string prefix() const override { return prefix_; }

 private:
  void on_pose(const geometry_msgs::PoseStamped::ConstPtr& msg) {
    const auto& p = msg->pose.position;
    const auto& q = msg->pose.orientation;
    const double n = std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w);
    // A non-finite or degenerate pose is dropped: the pose then ages and the arm counts as lost.
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z) || !std::isfinite(n) ||
        n < 1e-6) {
      return;
    }
    pose_.p = {p.x, p.y, p.z};
    pose_.q = {q.x / n, q.y / n, q.z / n, q.w / n};
    pose_.stamp = std::chrono::steady_clock::now();
    pose_.have = true;
  }
  void on_fingers(const kinova_msgs::FingerPosition::ConstPtr& msg) {
    if (std::isfinite(msg->finger1)) closure_ = std::clamp(msg->finger1 / 6800.0, 0.0, 1.0);
  }

  std::shared_ptr<Node> node_;
  std::string prefix_;
  ros::Publisher velocity_, velocity_fingers_;
  ros::Subscriber pose_sub_, fingers_sub_;
  PoseReading pose_;
  double closure_ = 0;
};

class RosTwistListener final : public TwistListener {
 public:
  RosTwistListener(std::shared_ptr<Node> node, const std::string& topic) : node_(std::move(node)) {
    sub_ = handle_of(*node_).subscribe(topic, 1, &RosTwistListener::on_twist, this,
                                       ros::TransportHints().tcpNoDelay());
  }

  bool take(std::array<double, 6>& out) override {
    if (!fresh_) return false;
    out = last_;
    fresh_ = false;
    return true;
  }

  int publishers() const override { return static_cast<int>(sub_.getNumPublishers()); }

 private:
  void on_twist(const geometry_msgs::Twist::ConstPtr& m) {
    last_ = {m->linear.x, m->linear.y, m->linear.z, m->angular.x, m->angular.y, m->angular.z};
    fresh_ = true;
  }

  std::shared_ptr<Node> node_;
  ros::Subscriber sub_;
  std::array<double, 6> last_{};
  bool fresh_ = false;
};

}  // namespace

std::unique_ptr<KinovaLink> make_kinova_link(std::shared_ptr<Node> node, const std::string& robot) {
  return std::make_unique<RosKinovaLink>(std::move(node), robot);
}

std::unique_ptr<TwistListener> make_twist_listener(std::shared_ptr<Node> node,
                                                   const std::string& topic) {
  return std::make_unique<RosTwistListener>(std::move(node), topic);
}

}  // namespace mdesc::live::detail::ros_bridge
