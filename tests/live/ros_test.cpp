// End to end with a real roscore (loopback, free port, ROS_HOME in a temp folder), the stand-in
// kinova-ros driver (fake_jaco_driver.cpp) and the loop as a process (live_harness.cpp):
// commands arrive at 100 Hz, the pose is read back, and every fault path (SIGINT, driver killed,
// master killed, input publisher gone) ends with zero velocity commanded.
#include <arpa/inet.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>

#include <nlohmann/json.hpp>
#include <sstream>

#include "live_test_support.hpp"
#include "mdesc/live/input.hpp"
#include "process.hpp"

namespace mdesc::live {
namespace {

using namespace std::chrono_literals;
using testing::Child;
using testing::Pipe;
using testing::TempDir;

long long monotonic_ns() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<long long>(ts.tv_sec) * 1000000000LL + ts.tv_nsec;
}

/// Nanoseconds to seconds.
double secs(long long ns) { return static_cast<double>(ns) * 1e-9; }

/// One velocity command as the stand-in driver logged it.
struct Received {
  long long ns = 0;  // CLOCK_MONOTONIC arrival time
  std::string kind;  // "v" PoseVelocity, "vf" PoseVelocityWithFingers
  std::array<double, 6> v{};
  bool zero() const {
    return std::all_of(v.begin(), v.end(), [](double x) { return x == 0; });
  }
};

struct DriverLog {
  std::vector<Received> commands;
  std::vector<std::array<double, 3>> poses;
  bool ready = false;
};

DriverLog read_driver_log(const std::filesystem::path& path) {
  DriverLog log;
  for (const auto& line : testing::read_lines(path)) {
    std::istringstream in(line);
    std::string tag;
    in >> tag;
    if (tag == "ready") {
      log.ready = true;
    } else if (tag == "cmd") {
      Received r;
      double fingers;
      in >> r.ns >> r.kind >> r.v[0] >> r.v[1] >> r.v[2] >> r.v[3] >> r.v[4] >> r.v[5] >> fingers;
      if (in) log.commands.push_back(r);
    } else if (tag == "pose") {
      long long ns;
      std::array<double, 3> p{};
      in >> ns >> p[0] >> p[1] >> p[2];
      if (in) log.poses.push_back(p);
    }
  }
  return log;
}

int free_tcp_port() {
  const int s = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t len = sizeof a;
  int port = 0;
  if (::bind(s, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0 &&
      ::getsockname(s, reinterpret_cast<sockaddr*>(&a), &len) == 0) {
    port = ntohs(a.sin_port);
  }
  ::close(s);
  return port;
}

bool port_open(int port) {
  const int s = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(static_cast<std::uint16_t>(port));
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  const bool ok = ::connect(s, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0;
  ::close(s);
  return ok;
}

/// Pids of every descendant of `root` (roslaunch puts rosmaster in its own process group).
std::vector<pid_t> descendants(pid_t root) {
  std::vector<std::pair<pid_t, pid_t>> parent_of;
  for (const auto& e : std::filesystem::directory_iterator("/proc")) {
    const std::string name = e.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::ifstream stat(e.path() / "stat");
    std::string text;
    std::getline(stat, text);
    const auto close = text.rfind(')');
    if (close == std::string::npos) continue;
    std::istringstream rest(text.substr(close + 2));
    char state;
    pid_t ppid;
    if (rest >> state >> ppid) parent_of.emplace_back(std::stoi(name), ppid);
  }
  std::vector<pid_t> out{root};
  for (std::size_t i = 0; i < out.size(); ++i) {
    for (const auto& [pid, ppid] : parent_of) {
      if (ppid == out[i]) out.push_back(pid);
    }
  }
  out.erase(out.begin());
  return out;
}

/// A roscore on a free loopback port, with every ROS file in a temp folder.
class RosWorld {
 public:
  RosWorld() {
    port_ = free_tcp_port();
    env_ = {"ROS_MASTER_URI=http://127.0.0.1:" + std::to_string(port_),
            "ROS_IP=127.0.0.1",
            "ROS_HOSTNAME=",
            "ROS_NAMESPACE=",
            "ROS_HOME=" + (dir_.path / "ros").string(),
            "ROS_LOG_DIR=" + (dir_.path / "ros" / "log").string(),
            "ROSCONSOLE_STDOUT_LINE_BUFFERED=1"};
  }
  ~RosWorld() {
    // Children first (rosmaster, rosout), then the processes the test started.
    if (roscore_.started()) {
      for (const pid_t p : descendants(roscore_.pid())) ::kill(p, SIGKILL);
    }
  }

  /// Why the ROS tests cannot run here, or empty.
  static std::string missing() {
    if (!built_with_ros()) return "built without ROS 1 (libroscpp-dev, python3-gencpp)";
#ifndef MDESC_FAKE_JACO_DRIVER
    return "the stand-in driver was not built";
#else
    if (!testing::find_program("roscore")) return "roscore is not installed (Debian: ros-core)";
    return {};
#endif
  }

  const std::filesystem::path& dir() const { return dir_.path; }

  ::testing::AssertionResult start_master() {
    roscore_ = Child::spawn({*testing::find_program("roscore"), "-p", std::to_string(port_)}, env_,
                            dir_.path, dir_.path / "roscore.log");
    if (!testing::wait_until([&] { return port_open(port_); }, 30s, 20ms)) {
      return ::testing::AssertionFailure() << "roscore did not start:\n"
                                           << testing::slurp(dir_.path / "roscore.log");
    }
    return ::testing::AssertionSuccess();
  }

  /// Kills the master for good: rosmaster (its own process group) and roscore.
  void kill_master() {
    for (const pid_t p : descendants(roscore_.pid())) ::kill(p, SIGKILL);
    roscore_.kill_group(SIGKILL);
    roscore_.reap(2s);
  }

  Child start_driver(const std::string& log, bool observer = false) {
#ifdef MDESC_FAKE_JACO_DRIVER
    std::vector<std::string> argv{MDESC_FAKE_JACO_DRIVER, "--robot", "j2n6s300", "--log",
                                  (dir_.path / log).string()};
    if (observer) argv.push_back("--observer");
    return Child::spawn(argv, env_, dir_.path, dir_.path / (log + ".out"));
#else
    (void)log;
    (void)observer;
    return {};
#endif
  }

  ::testing::AssertionResult wait_ready(const std::string& log) {
    if (testing::wait_until([&] { return read_driver_log(dir_.path / log).ready; }, 30s, 20ms)) {
      return ::testing::AssertionSuccess();
    }
    return ::testing::AssertionFailure() << log << " never became ready:\n"
                                         << testing::slurp(dir_.path / (log + ".out"));
  }

  Child start_harness(const std::vector<std::string>& args, int stdin_fd) {
    std::vector<std::string> argv{MDESC_LIVE_HARNESS};
    argv.insert(argv.end(), args.begin(), args.end());
    return Child::spawn(argv, env_, dir_.path, dir_.path / "harness.log", stdin_fd);
  }

  ::testing::AssertionResult wait_running() {
    if (testing::wait_until([&] { return harness_log().find("running:") != std::string::npos; },
                            30s, 20ms)) {
      return ::testing::AssertionSuccess();
    }
    return ::testing::AssertionFailure() << "the harness did not start:\n" << harness_log();
  }

  std::string harness_log() const { return testing::slurp(dir_.path / "harness.log"); }

  const std::vector<std::string>& env() const { return env_; }

  /// Waits until `log` holds `n` non-zero commands.
  bool wait_moving(const std::string& log, std::size_t n) {
    return testing::wait_until(
        [&] {
          const auto d = read_driver_log(dir_.path / log);
          return static_cast<std::size_t>(
                     std::count_if(d.commands.begin(), d.commands.end(),
                                   [](const Received& r) { return !r.zero(); })) >= n;
        },
        20s, 10ms);
  }

  /// First command at or after `since_ns` that is zero, once one arrived (bounded wait).
  std::optional<Received> wait_zero_after(const std::string& log, long long since_ns) {
    std::optional<Received> hit;
    testing::wait_until(
        [&] {
          for (const auto& r : read_driver_log(dir_.path / log).commands) {
            if (r.ns >= since_ns && r.zero()) {
              hit = r;
              return true;
            }
          }
          return false;
        },
        5s, 10ms);
    return hit;
  }

 private:
  TempDir dir_;
  int port_ = 0;
  std::vector<std::string> env_;
  Child roscore_;
};

/// The loop's report, the JSON line the harness prints at exit.
nlohmann::json harness_report(const std::string& log) {
  std::istringstream in(log);
  for (std::string line; std::getline(in, line);) {
    if (!line.empty() && line.front() == '{') return nlohmann::json::parse(line, nullptr, false);
  }
  return {};
}

/// Exit status 130 within a bounded time.
::testing::AssertionResult exits_130(Child& c, const RosWorld& w) {
  const auto st = c.reap(10s);
  if (!st) return ::testing::AssertionFailure() << "still running:\n" << w.harness_log();
  if (!WIFEXITED(*st) || WEXITSTATUS(*st) != 130) {
    return ::testing::AssertionFailure() << "wait status " << *st << ":\n" << w.harness_log();
  }
  return ::testing::AssertionSuccess();
}

/// After the first zero, nothing but zeros.
void expect_only_zeros_from(const DriverLog& log, long long from_ns) {
  std::size_t after = 0;
  for (const auto& r : log.commands) {
    if (r.ns < from_ns) continue;
    ++after;
    EXPECT_TRUE(r.zero()) << "non-zero command " << secs(r.ns - from_ns) * 1e3 << " ms later";
  }
  EXPECT_GE(after, 1u);
}

#define SKIP_WITHOUT_ROS()                                         \
  if (const std::string why = RosWorld::missing(); !why.empty()) { \
    GTEST_SKIP() << why;                                           \
  }

/// roscore, the stand-in driver (and an observer), and the loop moving the arm with one latched
/// ndjson `command`, once the watched log shows it moving.
struct MovingArm {
  ::testing::AssertionResult start(const std::string& command, bool with_observer,
                                   std::vector<std::string> extra = {}, std::size_t needed = 30) {
    if (auto r = w.start_master(); !r) return r;
    driver = w.start_driver("driver.log");
    if (with_observer) observer = w.start_driver("observer.log", /*observer=*/true);
    if (auto r = w.wait_ready("driver.log"); !r) return r;
    if (with_observer) {
      if (auto r = w.wait_ready("observer.log"); !r) return r;
    }
    std::vector<std::string> args{"--arm", "ros", "--input", "ndjson:-", "--input-timeout", "0"};
    args.insert(args.end(), extra.begin(), extra.end());
    harness = w.start_harness(args, commands.read_fd);
    if (auto r = w.wait_running(); !r) return r;
    if (!commands.write(command + "\n")) return ::testing::AssertionFailure() << "pipe";
    if (!w.wait_moving(with_observer ? "observer.log" : "driver.log", needed)) {
      return ::testing::AssertionFailure() << "the arm never moved:\n" << w.harness_log();
    }
    return ::testing::AssertionSuccess();
  }
  RosWorld w;
  Pipe commands;
  Child driver, observer, harness;
};

TEST(LiveRosEndToEnd, CommandsAt100HzPoseReadBackAndSigintStops) {
  SKIP_WITHOUT_ROS();
  MovingArm m;
  RosWorld& w = m.w;
  Child& harness = m.harness;
  const auto rec = w.dir() / "rec.trace.ndjson";
  ASSERT_TRUE(m.start("{\"linear\":[0.05,0,0]}", false,
                      {"--arm", "ros:j2n6s300", "--record", rec.string()}, 260));

  // The rate, measured where it matters: at the driver, over the moving commands (>= 2.5 s).
  auto log = read_driver_log(w.dir() / "driver.log");
  std::vector<long long> times;
  for (const auto& r : log.commands) {
    if (!r.zero()) times.push_back(r.ns);
  }
  ASSERT_GE(times.size(), 260u);
  const double span = secs(times.back() - times.front());
  const double rate = static_cast<double>(times.size() - 1) / span;
  EXPECT_NEAR(rate, 100.0, 2.0) << times.size() << " commands in " << span << " s";
  for (const auto& r : log.commands) {
    if (!r.zero()) {
      EXPECT_FLOAT_EQ(static_cast<float>(r.v[0]), 0.05f);
    }
  }

  const long long sigint_ns = monotonic_ns();
  harness.signal(SIGINT);
  ASSERT_TRUE(exits_130(harness, w));
  log = read_driver_log(w.dir() / "driver.log");
  const auto first_zero =
      std::find_if(log.commands.begin(), log.commands.end(),
                   [&](const Received& r) { return r.ns >= sigint_ns && r.zero(); });
  ASSERT_NE(first_zero, log.commands.end());
  ::testing::Test::RecordProperty("sigint_to_zero_ms",
                                  std::to_string(secs(first_zero->ns - sigint_ns) * 1e3));
  ::testing::Test::RecordProperty("rate_hz", std::to_string(rate));
  EXPECT_LT(secs(first_zero->ns - sigint_ns), 0.05);
  expect_only_zeros_from(log, first_zero->ns);
  EXPECT_TRUE(log.commands.back().zero());
  const auto report = harness_report(w.harness_log());
  EXPECT_EQ(report.value("reason", ""), "interrupted");
  EXPECT_EQ(report.value("signal", 0), SIGINT);

  // The pose was read back from tool_pose: every recorded position is one the driver published,
  // and the arm moved +x as commanded.
  const auto lines = testing::read_lines(rec);
  ASSERT_GT(lines.size(), 100u);
  std::size_t samples = 0;
  double first_x = 0, last_x = 0;
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const auto j = nlohmann::json::parse(lines[i]);
    if (!j.contains("position")) continue;
    const std::array<double, 3> p{j["position"][0], j["position"][1], j["position"][2]};
    EXPECT_TRUE(std::any_of(log.poses.begin(), log.poses.end(),
                            [&](const auto& q) {
                              return std::abs(q[0] - p[0]) < 1e-12 &&
                                     std::abs(q[1] - p[1]) < 1e-12 && std::abs(q[2] - p[2]) < 1e-12;
                            }))
        << "position " << lines[i] << " was never published by the driver";
    if (samples++ == 0) first_x = p[0];
    last_x = p[0];
  }
  // 0.05 m/s for >= 2.6 s; the last pose is at most a couple of 10 Hz periods old.
  EXPECT_GT(last_x - first_x, 0.05 * 2.4);
  EXPECT_NEAR(last_x, log.poses.back()[0], 0.05 * 0.25);
}

TEST(LiveRosEndToEnd, DriverKilledZeroesTheCommand) {
  SKIP_WITHOUT_ROS();
  MovingArm m;
  RosWorld& w = m.w;
  Child &driver = m.driver, &harness = m.harness;
  ASSERT_TRUE(m.start("{\"linear\":[0,0.04,0],\"angular\":[0,0,0.1]}", true));

  driver.signal(SIGKILL);
  ASSERT_TRUE(driver.reap(2s));
  const long long kill_ns = monotonic_ns();
  const auto zero = w.wait_zero_after("observer.log", kill_ns);
  ASSERT_TRUE(zero) << w.harness_log();
  // Its tool_pose (10 Hz) stops: lost after the arm's 0.25 s pose timeout, plus one cycle.
  ::testing::Test::RecordProperty("driver_kill_to_zero_ms",
                                  std::to_string(secs(zero->ns - kill_ns) * 1e3));
  EXPECT_LT(secs(zero->ns - kill_ns), 0.4);
  ASSERT_TRUE(testing::wait_until(
      [&] {
        return read_driver_log(w.dir() / "observer.log").commands.back().ns >
               zero->ns + 300'000'000;
      },
      5s));
  expect_only_zeros_from(read_driver_log(w.dir() / "observer.log"), zero->ns);

  harness.signal(SIGINT);
  ASSERT_TRUE(exits_130(harness, w));
  EXPECT_THAT(w.harness_log(), ::testing::HasSubstr("arm-lost"));
  EXPECT_GT(harness_report(w.harness_log())["faults"].value("arm-lost", 0), 0);
}

TEST(LiveRosEndToEnd, MasterKilledZeroesTheCommand) {
  SKIP_WITHOUT_ROS();
  MovingArm m;
  RosWorld& w = m.w;
  Child& harness = m.harness;
  ASSERT_TRUE(m.start("{\"linear\":[0,0,-0.03]}", false));

  w.kill_master();
  const long long kill_ns = monotonic_ns();
  // The driver keeps its peer-to-peer connection, so it sees what the loop does next.
  const auto zero = w.wait_zero_after("driver.log", kill_ns);
  ASSERT_TRUE(zero) << w.harness_log();
  ::testing::Test::RecordProperty("master_kill_to_zero_ms",
                                  std::to_string(secs(zero->ns - kill_ns) * 1e3));
  EXPECT_LT(secs(zero->ns - kill_ns), 0.3);  // watchdog period 50 ms + one cycle
  ASSERT_TRUE(testing::wait_until(
      [&] {
        return read_driver_log(w.dir() / "driver.log").commands.back().ns > zero->ns + 300'000'000;
      },
      5s));
  expect_only_zeros_from(read_driver_log(w.dir() / "driver.log"), zero->ns);

  // Shutting down without a master must not hang.
  harness.signal(SIGINT);
  ASSERT_TRUE(exits_130(harness, w));
  EXPECT_GT(harness_report(w.harness_log())["faults"].value("arm-lost", 0), 0);
}

TEST(LiveRosEndToEnd, SpacenavTwistTopicDrivesTheLoop) {
  SKIP_WITHOUT_ROS();
  const auto rostopic = testing::find_program("rostopic");
  if (!rostopic) GTEST_SKIP() << "rostopic is not installed (Debian: ros-core)";
  RosWorld w;
  ASSERT_TRUE(w.start_master());
  const auto rec = w.dir() / "rec.trace.ndjson";
  Child harness = w.start_harness(
      {"--arm", "none", "--input", "ros", "--input-timeout", "0.3", "--record", rec.string()}, -1);
  ASSERT_TRUE(w.wait_running());
  // spacenav_node's output: REP-103, normalised to [-1, 1].
  Child publisher =
      Child::spawn({*rostopic, "pub", "-r", "50", "/spacenav/twist", "geometry_msgs/Twist",
                    "{linear: {x: 0.5, y: 0.0, z: 0.0}, angular: {x: 0.0, y: 0.0, z: -1.0}}"},
                   w.env(), w.dir(), w.dir() / "rostopic.log");
  auto sample_where = [&](auto pred) -> std::optional<nlohmann::json> {
    std::optional<nlohmann::json> hit;
    testing::wait_until(
        [&] {
          const auto lines = testing::read_lines(rec);
          for (std::size_t i = 1; i < lines.size(); ++i) {
            const auto j = nlohmann::json::parse(lines[i], nullptr, false);
            if (j.contains("linear") && pred(j)) {
              hit = j;
              return true;
            }
          }
          return false;
        },
        30s, 20ms);
    return hit;
  };
  const auto moving =
      sample_where([](const auto& j) { return j["linear"][0].template get<double>() > 0; });
  ASSERT_TRUE(moving) << testing::slurp(w.dir() / "rostopic.log") << w.harness_log();
  // Default shaping: dead zone 0.05, 0.15 m/s and 0.5 rad/s at full deflection.
  const CommandShaping shaping;
  const Twist expected = shaping.shape({0.5, 0, 0, 0, 0, -1.0});
  EXPECT_NEAR((*moving)["linear"][0].get<double>(), expected.v_B.x(), 1e-9);
  EXPECT_NEAR((*moving)["angular"][2].get<double>(), expected.w_B.z(), 1e-9);

  // The publisher dies without unregistering (roscpp keeps retrying it): its silence zeroes the
  // command after the input timeout.
  publisher.signal(SIGKILL);
  ASSERT_TRUE(publisher.reap(2s));
  const double t_moving = (*moving)["t"].get<double>();
  const auto stopped = sample_where([&](const auto& j) {
    return j["t"].template get<double>() > t_moving && j["linear"][0].template get<double>() == 0;
  });
  ASSERT_TRUE(stopped) << w.harness_log();
  harness.signal(SIGINT);
  ASSERT_TRUE(exits_130(harness, w));
  EXPECT_GT(harness_report(w.harness_log())["faults"].value("input-silent", 0), 0);
}

// The real `mdesc live` (the recognizer, not the harness's trivial engine) against roscore and
// the stand-in driver: 100 Hz at the driver, intentions printed, SIGINT ends with zeros.
TEST(LiveRosEndToEnd, MdescLiveDrivesTheArmAt100HzAndSigintStops) {
  SKIP_WITHOUT_ROS();
  RosWorld w;
  ASSERT_TRUE(w.start_master());
  Child driver = w.start_driver("driver.log");
  ASSERT_TRUE(w.wait_ready("driver.log"));
  Pipe commands;
  const std::string src = MDESC_SOURCE_DIR;
  Child live = Child::spawn({MDESC_BINARY, "live", src + "/domains/kitchen.pddl",
                             src + "/examples/kitchen/kitchen.world.json", "--arm", "ros:j2n6s300",
                             "--input", "ndjson:-", "--input-timeout", "0", "--format", "ndjson"},
                            w.env(), w.dir(), w.dir() / "live.log", commands.read_fd);
  const auto log = [&] { return testing::slurp(w.dir() / "live.log"); };
  ASSERT_TRUE(
      testing::wait_until([&] { return log().find("-> ") != std::string::npos; }, 30s, 20ms))
      << log();
  ASSERT_TRUE(commands.write("{\"linear\":[0.02,0.02,-0.02]}\n"));
  ASSERT_TRUE(w.wait_moving("driver.log", 200)) << log();

  auto driven = read_driver_log(w.dir() / "driver.log");
  std::vector<long long> times;
  for (const auto& r : driven.commands) {
    if (!r.zero()) times.push_back(r.ns);
  }
  const double rate = static_cast<double>(times.size() - 1) / secs(times.back() - times.front());
  EXPECT_NEAR(rate, 100.0, 2.0) << times.size() << " commands";
  ::testing::Test::RecordProperty("mdesc_live_rate_hz", std::to_string(rate));

  const long long sigint_ns = monotonic_ns();
  live.signal(SIGINT);
  const auto st = live.reap(10s);
  ASSERT_TRUE(st && WIFEXITED(*st) && WEXITSTATUS(*st) == 130) << log();
  // The driver logs what it received on its own schedule: wait (bounded) until the zeros
  // that were sent before mdesc exited show up in its log.
  auto zero_after_sigint = [&](const Received& r) { return r.ns >= sigint_ns && r.zero(); };
  testing::wait_until(
      [&] {
        auto d = read_driver_log(w.dir() / "driver.log");
        return std::any_of(d.commands.begin(), d.commands.end(), zero_after_sigint);
      },
      3s, 20ms);
  driven = read_driver_log(w.dir() / "driver.log");
  const auto first_zero =
      std::find_if(driven.commands.begin(), driven.commands.end(), zero_after_sigint);
  ASSERT_NE(first_zero, driven.commands.end());
  EXPECT_LT(secs(first_zero->ns - sigint_ns), 0.05);
  expect_only_zeros_from(driven, first_zero->ns);
  // One ndjson line per cycle with the recognizer's answer, and the statistics at the end.
  EXPECT_THAT(log(), ::testing::HasSubstr("\"intention\":"));
  EXPECT_THAT(log(), ::testing::HasSubstr("jitter p50"));
}

}  // namespace
}  // namespace mdesc::live
