// A stand-in for kinova-ros' j2n6s300_driver, for the end-to-end tests: it integrates every
// commanded Cartesian velocity as one 10 ms step (the driver's 100 Hz contract) and publishes
// the resulting tool_pose (10 Hz, as the real driver) and finger_position. Every command it
// receives is logged with its CLOCK_MONOTONIC arrival time, so the test can measure the rate
// and see the last command. In --observer mode it only listens (to see commands after the
// driver itself was killed).
//
//   mdesc_fake_jaco_driver --robot j2n6s300 --log FILE [--observer] [--pose-rate HZ]
#include <geometry_msgs/PoseStamped.h>
#include <kinova_msgs/FingerPosition.h>
#include <kinova_msgs/PoseVelocity.h>
#include <kinova_msgs/PoseVelocityWithFingers.h>
#include <ros/ros.h>
#include <time.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

namespace {

std::FILE* g_log = nullptr;
double g_p[3] = {0.21, -0.26, 0.48};  // about the JACO2 home position (m)
double g_fingers = 0, g_finger_target = 0;

long long monotonic_ns() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<long long>(ts.tv_sec) * 1000000000LL + ts.tv_nsec;
}

template <class Msg>
void log_command(const char* kind, const Msg& m, double fingers) {
  std::fprintf(g_log, "cmd %lld %s %.9g %.9g %.9g %.9g %.9g %.9g %.9g\n", monotonic_ns(), kind,
               m.twist_linear_x, m.twist_linear_y, m.twist_linear_z, m.twist_angular_x,
               m.twist_angular_y, m.twist_angular_z, fingers);
  std::fflush(g_log);
}

template <class Msg>
void integrate(const Msg& m) {
  g_p[0] += m.twist_linear_x * 0.01;
  g_p[1] += m.twist_linear_y * 0.01;
  g_p[2] += m.twist_linear_z * 0.01;
}

void on_velocity(const kinova_msgs::PoseVelocity::ConstPtr& m) {
  log_command("v", *m, -1);
  integrate(*m);
}

void on_velocity_fingers(const kinova_msgs::PoseVelocityWithFingers::ConstPtr& m) {
  log_command("vf", *m, m->fingers_closure_percentage);
  integrate(*m);
  g_finger_target = m->fingers_closure_percentage / 100.0 * 6800.0;
}

}  // namespace

int main(int argc, char** argv) {
  std::string robot = "j2n6s300", log_path;
  bool observer = false;
  double pose_rate = 10;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--robot" && i + 1 < argc) {
      robot = argv[++i];
    } else if (a == "--log" && i + 1 < argc) {
      log_path = argv[++i];
    } else if (a == "--observer") {
      observer = true;
    } else if (a == "--pose-rate" && i + 1 < argc) {
      pose_rate = std::atof(argv[++i]);
    } else {
      std::fprintf(stderr, "usage: %s --robot NAME --log FILE [--observer] [--pose-rate HZ]\n",
                   argv[0]);
      return 2;
    }
  }
  g_log = log_path.empty() ? stdout : std::fopen(log_path.c_str(), "a");
  if (!g_log) return 2;
  int ros_argc = 1;
  ros::init(ros_argc, argv, observer ? robot + "_observer" : robot + "_driver");
  ros::NodeHandle nh("/" + robot + "_driver");
  auto sub_v =
      nh.subscribe("in/cartesian_velocity", 100, on_velocity, ros::TransportHints().tcpNoDelay());
  auto sub_vf = nh.subscribe("in/cartesian_velocity_with_fingers", 100, on_velocity_fingers,
                             ros::TransportHints().tcpNoDelay());
  ros::Publisher pose_pub, fingers_pub;
  ros::WallTimer timer;
  if (!observer) {
    pose_pub = nh.advertise<geometry_msgs::PoseStamped>("out/tool_pose", 2);
    fingers_pub = nh.advertise<kinova_msgs::FingerPosition>("out/finger_position", 2);
    timer = nh.createWallTimer(ros::WallDuration(1.0 / pose_rate), [&](const ros::WallTimerEvent&) {
      // The fingers move toward their target at 3400 units/s.
      const double step = 3400.0 / pose_rate;
      if (g_fingers < g_finger_target) g_fingers = std::min(g_fingers + step, g_finger_target);
      if (g_fingers > g_finger_target) g_fingers = std::max(g_fingers - step, g_finger_target);
      geometry_msgs::PoseStamped pose;
      pose.header.stamp = ros::Time::now();
      pose.header.frame_id = robot + "_link_base";
      pose.pose.position.x = g_p[0];
      pose.pose.position.y = g_p[1];
      pose.pose.position.z = g_p[2];
      pose.pose.orientation.w = 1.0;
      pose_pub.publish(pose);
      kinova_msgs::FingerPosition f;
      f.finger1 = f.finger2 = f.finger3 = static_cast<float>(g_fingers);
      fingers_pub.publish(f);
      std::fprintf(g_log, "pose %lld %.17g %.17g %.17g\n", monotonic_ns(), g_p[0], g_p[1], g_p[2]);
      std::fflush(g_log);
    });
  }
  std::fprintf(g_log, "ready\n");
  std::fflush(g_log);
  ros::spin();
  return 0;
}
