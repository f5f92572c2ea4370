// roscpp side of the ROS backends (C++17: see ros_bridge.hpp).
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
#include <thread>

namespace mdesc::live::detail::ros_bridge {

struct Node::Impl {
  ros::CallbackQueue queue;
  std::unique_ptr<ros::NodeHandle> nh;
  std::atomic<bool> master_ok{true}, done{false};
  std::thread watchdog;
};

std::shared_ptr<Node> Node::acquire(double timeout, std::string& error) {
  static std::mutex mu;
  static std::weak_ptr<Node> current;
  static bool initialised = false;
  std::lock_guard<std::mutex> lock(mu);
  if (auto s = current.lock()) return s;
  if (initialised) {
    error = "the ROS node of this process was shut down; it cannot be started again";
    return nullptr;
  }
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
    if (std::chrono::steady_clock::now() >= end) {
      error = "no ROS master at " + ros::master::getURI() +
              " (is roscore running? see ROS_MASTER_URI)";
      return nullptr;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  std::shared_ptr<Node> node(new Node());
  current = node;
  return node;
}

Node::Node() : impl_(std::make_unique<Impl>()) {
  impl_->nh = std::make_unique<ros::NodeHandle>();
  impl_->nh->setCallbackQueue(&impl_->queue);
  Impl* impl = impl_.get();
  impl_->watchdog = std::thread([impl] {
    while (!impl->done) {
      impl->master_ok = ros::master::check() && ros::ok();
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
  });
}

Node::~Node() {
  impl_->done = true;
  if (impl_->watchdog.joinable()) impl_->watchdog.join();
  impl_->nh.reset();
  ros::shutdown();
}

void Node::spin_once() { impl_->queue.callAvailable(ros::WallDuration(0)); }
bool Node::master_ok() const { return impl_->master_ok.load(); }
std::string Node::master_uri() const { return ros::master::getURI(); }

struct KinovaLink::Impl {
  std::shared_ptr<Node> node;
  std::string prefix;
  ros::Publisher velocity, velocity_fingers;
  ros::Subscriber pose_sub, fingers_sub;
  PoseReading pose;
  double closure = 0;

  void on_pose(const geometry_msgs::PoseStamped::ConstPtr& msg) {
    const auto& p = msg->pose.position;
    const auto& q = msg->pose.orientation;
    const double n = std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w);
    // A non-finite or degenerate pose is dropped: the pose then ages and the arm counts as lost.
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z) || !std::isfinite(n) ||
        n < 1e-6) {
      return;
    }
    pose.p = {p.x, p.y, p.z};
    pose.q = {q.x / n, q.y / n, q.z / n, q.w / n};
    pose.stamp = std::chrono::steady_clock::now();
    pose.have = true;
  }
  void on_fingers(const kinova_msgs::FingerPosition::ConstPtr& msg) {
    if (std::isfinite(msg->finger1)) closure = std::clamp(msg->finger1 / 6800.0, 0.0, 1.0);
  }
};

KinovaLink::KinovaLink(std::shared_ptr<Node> node, const std::string& robot)
    : impl_(std::make_unique<Impl>()) {
  impl_->node = std::move(node);
  impl_->prefix = "/" + robot + "_driver/";
  ros::NodeHandle& nh = *impl_->node->impl().nh;
  const std::string& ns = impl_->prefix;
  // Queue of 1: a late command is replaced, never queued (the driver would keep moving).
  impl_->velocity = nh.advertise<kinova_msgs::PoseVelocity>(ns + "in/cartesian_velocity", 1);
  impl_->velocity_fingers = nh.advertise<kinova_msgs::PoseVelocityWithFingers>(
      ns + "in/cartesian_velocity_with_fingers", 1);
  impl_->pose_sub = nh.subscribe(ns + "out/tool_pose", 1, &Impl::on_pose, impl_.get(),
                                 ros::TransportHints().tcpNoDelay());
  impl_->fingers_sub =
      nh.subscribe(ns + "out/finger_position", 1, &Impl::on_fingers, impl_.get());
}

KinovaLink::~KinovaLink() = default;

template <class Msg>
static void fill(Msg& m, const std::array<double, 6>& v) {
  m.twist_linear_x = static_cast<float>(v[0]);
  m.twist_linear_y = static_cast<float>(v[1]);
  m.twist_linear_z = static_cast<float>(v[2]);
  m.twist_angular_x = static_cast<float>(v[3]);
  m.twist_angular_y = static_cast<float>(v[4]);
  m.twist_angular_z = static_cast<float>(v[5]);
}

void KinovaLink::publish(const std::array<double, 6>& v, bool with_fingers,
                         double closure_percentage) {
  if (with_fingers) {
    kinova_msgs::PoseVelocityWithFingers m;
    fill(m, v);
    m.fingers_closure_percentage = static_cast<float>(closure_percentage);
    impl_->velocity_fingers.publish(m);
  } else {
    kinova_msgs::PoseVelocity m;
    fill(m, v);
    impl_->velocity.publish(m);
  }
}

PoseReading KinovaLink::pose() const { return impl_->pose; }
double KinovaLink::finger_closure() const { return impl_->closure; }
int KinovaLink::command_subscribers() const {
  return static_cast<int>(impl_->velocity.getNumSubscribers());
}
int KinovaLink::pose_publishers() const {
  return static_cast<int>(impl_->pose_sub.getNumPublishers());
}
std::string KinovaLink::prefix() const { return impl_->prefix; }

struct TwistListener::Impl {
  std::shared_ptr<Node> node;
  ros::Subscriber sub;
  std::array<double, 6> last{};
  bool fresh = false;
  void on_twist(const geometry_msgs::Twist::ConstPtr& m) {
    last = {m->linear.x, m->linear.y, m->linear.z, m->angular.x, m->angular.y, m->angular.z};
    fresh = true;
  }
};

TwistListener::TwistListener(std::shared_ptr<Node> node, const std::string& topic)
    : impl_(std::make_unique<Impl>()) {
  impl_->node = std::move(node);
  impl_->sub = impl_->node->impl().nh->subscribe(topic, 1, &Impl::on_twist, impl_.get(),
                                                 ros::TransportHints().tcpNoDelay());
}

TwistListener::~TwistListener() = default;

bool TwistListener::take(std::array<double, 6>& out) {
  if (!impl_->fresh) return false;
  out = impl_->last;
  impl_->fresh = false;
  return true;
}

int TwistListener::publishers() const { return static_cast<int>(impl_->sub.getNumPublishers()); }

}  // namespace mdesc::live::detail::ros_bridge
