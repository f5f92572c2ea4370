// --input keyboard: the key map and its hold times (no terminal), then the real binary on a
// pseudo-terminal: keys typed into the master move the sim arm, g grasps, ^C stops it with the
// terminal's settings restored, q ends the run, and without a terminal the input is refused.
#include "mdesc/live/keyboard.hpp"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/ioctl.h>
#include <sys/wait.h>
#include <termios.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "live_cli_support.hpp"

extern char** environ;

namespace mdesc::live {
namespace {

using namespace std::chrono_literals;
using testing::TempDir;

// ---- the mapping -------------------------------------------------------------------------

TEST(KeyboardMap, EveryKeyHasItsAxisSignOrAction) {
  const std::string_view axes = "wsadrfikjluo";
  for (std::size_t i = 0; i < axes.size(); ++i) {
    for (const char c : {axes[i], static_cast<char>(axes[i] - 'a' + 'A')}) {
      const KeyAction a = key_action(c);
      EXPECT_EQ(a.kind, KeyAction::Kind::kAxis) << c;
      EXPECT_EQ(a.axis, static_cast<int>(i / 2)) << c;
      EXPECT_EQ(a.sign, i % 2 == 0 ? 1 : -1) << c;
    }
  }
  EXPECT_EQ(key_action(' ').kind, KeyAction::Kind::kStop);
  EXPECT_EQ(key_action('g').kind, KeyAction::Kind::kEvent);
  EXPECT_EQ(key_action('g').event, OperatorEvent::kGrasp);
  EXPECT_EQ(key_action('H').event, OperatorEvent::kRelease);
  EXPECT_EQ(key_action('q').kind, KeyAction::Kind::kQuit);
  for (const char c : {'x', '1', '\r', '\0', '\x03'})
    EXPECT_EQ(key_action(c).kind, KeyAction::Kind::kNone) << int(c);
}

struct Typing {
  KeyboardOptions o;
  KeyboardMapper m{o};
  Clock::time_point t0 = Clock::now();
  std::vector<OperatorEvent> events;
  void type(std::string_view keys, Clock::duration at) {
    for (const char c : keys) m.feed(c, t0 + at, events);
  }
  Twist at(Clock::duration d) const { return m.command(t0 + d); }
};

TEST(KeyboardMap, APressHoldsItsAxisThenDecaysToZero) {
  Typing k;
  EXPECT_TRUE(k.at(0ms).is_zero());
  k.type("w", 0ms);
  EXPECT_EQ(k.at(0ms).v_B, Eigen::Vector3d(0.15, 0, 0));
  EXPECT_EQ(k.at(599ms).v_B, Eigen::Vector3d(0.15, 0, 0));
  EXPECT_TRUE(k.at(600ms).is_zero()) << "no repeat came: the key was let go";
  k.type("i", 700ms);
  EXPECT_EQ(k.at(700ms).w_B, Eigen::Vector3d(0.5, 0, 0));
  EXPECT_TRUE(k.at(700ms).v_B.isZero());
}

TEST(KeyboardMap, AutoRepeatKeepsTheCommandAndReleaseStopsItSoon) {
  Typing k;
  // A held key: the press, the repeat delay, then a repeat every 33 ms.
  k.type("d", 0ms);
  for (int i = 0; i < 20; ++i) k.type("d", 500ms + i * 33ms);
  const auto last = 500ms + 19 * 33ms;
  for (auto t = 0ms; t < last; t += 10ms)
    EXPECT_EQ(k.at(t).v_B, Eigen::Vector3d(0, -0.15, 0)) << t.count();
  EXPECT_FALSE(k.at(last + 149ms).is_zero());
  EXPECT_TRUE(k.at(last + 150ms).is_zero()) << "0.15 s after the last repeat";
}

TEST(KeyboardMap, AxesCombineOppositeKeysReplaceAndSpaceStopsAll) {
  Typing k;
  k.type("wrU", 0ms);
  EXPECT_EQ(k.at(10ms).v_B, Eigen::Vector3d(0.15, 0, 0.15));
  EXPECT_EQ(k.at(10ms).w_B, Eigen::Vector3d(0, 0, 0.5));
  k.type("s", 20ms);
  EXPECT_EQ(k.at(30ms).v_B, Eigen::Vector3d(-0.15, 0, 0.15));
  EXPECT_EQ(k.at(619ms).v_B.x(), -0.15) << "a new press holds from its own time";
  k.type(" ", 40ms);
  EXPECT_TRUE(k.at(40ms).is_zero());
}

TEST(KeyboardMap, SpeedsComeFromTheOptions) {
  KeyboardOptions o;
  o.linear_speed = 0.05;
  o.angular_speed = 0.2;
  KeyboardMapper m(o);
  std::vector<OperatorEvent> ev;
  const auto t = Clock::now();
  m.feed('f', t, ev);
  m.feed('l', t, ev);
  EXPECT_EQ(m.command(t).v_B, Eigen::Vector3d(0, 0, -0.05));
  EXPECT_EQ(m.command(t).w_B, Eigen::Vector3d(0, -0.2, 0));
}

TEST(KeyboardMap, EventsQuitAndArrowKeys) {
  Typing k;
  k.type("ghg", 0ms);
  EXPECT_EQ(k.events, (std::vector<OperatorEvent>{OperatorEvent::kGrasp, OperatorEvent::kRelease,
                                                  OperatorEvent::kGrasp}));
  EXPECT_TRUE(k.at(0ms).is_zero());
  k.type("\x1b[A", 0ms);
  EXPECT_EQ(k.at(0ms).v_B, Eigen::Vector3d(0.15, 0, 0)) << "up";
  k.type("\x1b[C", 0ms);
  EXPECT_EQ(k.at(0ms).v_B, Eigen::Vector3d(0.15, -0.15, 0)) << "right";
  k.type(" \x1bOD\x1b[1;2B", 0ms);  // SS3 left, then CSI down with parameters (shift)
  EXPECT_EQ(k.at(0ms).v_B, Eigen::Vector3d(-0.15, 0.15, 0));
  k.type(" \x1bw", 0ms);  // a lone ESC: the next key is an ordinary key
  EXPECT_EQ(k.at(0ms).v_B, Eigen::Vector3d(0.15, 0, 0));
  EXPECT_EQ(k.events.size(), 3u) << "the letters of a sequence are not keys";
  EXPECT_FALSE(k.m.quit());
  k.type("q", 0ms);
  EXPECT_TRUE(k.m.quit());
  EXPECT_TRUE(k.at(0ms).is_zero());
}

// ---- the real binary on a pseudo-terminal ------------------------------------------------

/// `mdesc ARGS` as the leader of a new session: with `tty` (a pty slave) as its controlling
/// terminal and standard input, else with no terminal at all and stdin from /dev/null. stdout
/// and stderr go to dir/out and dir/err.
pid_t spawn_in_session(const TempDir& dir, const std::vector<std::string>& args,
                       const std::string& tty) {
  std::vector<std::string> argv{MDESC_BINARY};
  argv.insert(argv.end(), args.begin(), args.end());
  std::vector<char*> cargv;
  for (auto& a : argv) cargv.push_back(a.data());
  cargv.push_back(nullptr);
  const std::string out = (dir.path / "out").string(), err = (dir.path / "err").string();
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::setsid();
    const int in = tty.empty() ? ::open("/dev/null", O_RDONLY) : ::open(tty.c_str(), O_RDWR);
    if (in < 0 || (!tty.empty() && ::ioctl(in, TIOCSCTTY, 0) != 0)) ::_exit(126);
    const int o = ::open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int e = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (o < 0 || e < 0 || ::chdir(MDESC_SOURCE_DIR) != 0) ::_exit(126);
    ::dup2(in, 0);
    ::dup2(o, 1);
    ::dup2(e, 2);
    ::execve(cargv[0], cargv.data(), environ);
    ::_exit(127);
  }
  return pid;
}

/// The exit code within `timeout`, else -1 (the child is then killed).
int wait_exit(pid_t pid, std::chrono::milliseconds timeout) {
  const auto end = std::chrono::steady_clock::now() + timeout;
  for (int st = 0;;) {
    if (::waitpid(pid, &st, WNOHANG) == pid) return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
    if (std::chrono::steady_clock::now() >= end) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, &st, 0);
      return -1;
    }
    std::this_thread::sleep_for(5ms);
  }
}

class Pty {
 public:
  bool ok() const { return pair_.ok(); }
  const std::string& name() const { return pair_.slave_path; }
  termios settings() const {
    termios t{};
    ::tcgetattr(pair_.slave, &t);
    return t;
  }
  void type(std::string_view keys) const {
    EXPECT_EQ(::write(pair_.master, keys.data(), keys.size()), ssize_t(keys.size()));
  }
  /// Drains what the child wrote to the terminal (nothing should block it).
  void drain() const {
    char buf[1024];
    ::fcntl(pair_.master, F_SETFL, O_NONBLOCK);
    while (::read(pair_.master, buf, sizeof buf) > 0) {
    }
  }
  /// Waits until the child switched the terminal to raw mode.
  bool wait_raw(pid_t pid, std::chrono::seconds timeout) const {
    const auto end = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < end) {
      if ((settings().c_lflag & ICANON) == 0) return true;
      if (::waitpid(pid, nullptr, WNOHANG) == pid) return false;
      std::this_thread::sleep_for(10ms);
    }
    return false;
  }

 private:
  testing::PtyPair pair_;  // the slave held open: its settings are read through it
};

std::vector<std::string> live_args(const TempDir& dir) {
  return {"live",
          testing::kDomain,
          testing::kWorld,
          "--input",
          "keyboard",
          "--arm",
          "sim",
          "--format",
          "ndjson",
          "--record",
          (dir.path / "rec.ndjson").string()};
}

TEST(KeyboardCli, KeysThroughAPtyMoveTheSimArmGraspAndCtrlCRestoresTheTerminal) {
  Pty pty;
  ASSERT_TRUE(pty.ok());
  const termios before = pty.settings();
  ASSERT_TRUE(before.c_lflag & ICANON);
  ASSERT_TRUE(before.c_lflag & ECHO);
  TempDir dir;
  const pid_t pid = spawn_in_session(dir, live_args(dir), pty.name());
  ASSERT_GT(pid, 0);
  ASSERT_TRUE(pty.wait_raw(pid, 60s)) << testing::slurp(dir.path / "err");
  const termios raw = pty.settings();
  EXPECT_FALSE(raw.c_lflag & ECHO);
  EXPECT_TRUE(raw.c_lflag & ISIG) << "^C must still raise SIGINT";
  EXPECT_EQ(raw.c_cc[VMIN], 0);
  EXPECT_EQ(raw.c_cc[VTIME], 0);

  // A held 'w': a press, then repeats every 30 ms; then a grasp, a pause, ^C.
  for (int i = 0; i < 40; ++i) {
    pty.type("w");
    std::this_thread::sleep_for(30ms);
  }
  pty.type("g");
  std::this_thread::sleep_for(800ms);
  pty.drain();
  pty.type("\x03");
  EXPECT_EQ(wait_exit(pid, 20s), 130) << testing::slurp(dir.path / "err");

  const termios after = pty.settings();
  EXPECT_TRUE(after.c_lflag & ICANON);
  EXPECT_TRUE(after.c_lflag & ECHO);
  EXPECT_EQ(after.c_lflag, before.c_lflag);
  EXPECT_EQ(after.c_iflag, before.c_iflag);
  EXPECT_EQ(after.c_cc[VMIN], before.c_cc[VMIN]);
  EXPECT_EQ(after.c_cc[VSUSP], before.c_cc[VSUSP]);

  std::size_t moving = 0, grasps = 0;
  bool stopped_at_end = false;
  for (const auto& j : testing::json_lines(dir.path / "out")) {
    ASSERT_TRUE(j.is_object());
    if (j["linear"][0].get<double>() > 0.14) ++moving;
    EXPECT_LE(std::abs(j["linear"][1].get<double>()) + std::abs(j["linear"][2].get<double>()),
              1e-12);
    if (j.contains("events")) grasps += j["events"][0]["event"] == "grasp" ? 1 : 0;
    stopped_at_end = j["linear"][0].get<double>() == 0.0;
    for (const auto& f : j["faults"]) EXPECT_NE(f, "input-silent") << "an open terminal is alive";
  }
  EXPECT_GT(moving, 60u) << "1.2 s of 'w' at 100 Hz, a loaded machine allowing";
  EXPECT_EQ(grasps, 1u);
  EXPECT_TRUE(stopped_at_end);
  // The recording has the sim hand's position: it went +x, and only x.
  std::vector<Eigen::Vector3d> p;
  for (const auto& j : testing::json_lines(dir.path / "rec.ndjson")) {
    if (j.contains("position"))
      p.emplace_back(j["position"][0], j["position"][1], j["position"][2]);
  }
  ASSERT_GE(p.size(), 2u);
  EXPECT_GT(p.back().x() - p.front().x(), 0.1);
  EXPECT_NEAR(p.back().y(), p.front().y(), 1e-9);
  EXPECT_NEAR(p.back().z(), p.front().z(), 1e-9);
}

TEST(KeyboardCli, QEndsTheRunWithExitZeroAndTheTerminalRestored) {
  Pty pty;
  ASSERT_TRUE(pty.ok());
  const termios before = pty.settings();
  TempDir dir;
  const pid_t pid = spawn_in_session(dir, live_args(dir), pty.name());
  ASSERT_TRUE(pty.wait_raw(pid, 60s)) << testing::slurp(dir.path / "err");
  pty.type("d");
  std::this_thread::sleep_for(100ms);
  pty.type("q");
  EXPECT_EQ(wait_exit(pid, 20s), 0) << testing::slurp(dir.path / "err");
  EXPECT_EQ(pty.settings().c_lflag, before.c_lflag);
  EXPECT_NE(testing::slurp(dir.path / "err").find("input ended: q pressed"), std::string::npos)
      << testing::slurp(dir.path / "err");
}

TEST(KeyboardCli, WithoutATerminalTheInputIsRefusedWithExitTwo) {
  TempDir dir;
  const pid_t pid = spawn_in_session(dir, live_args(dir), "");
  EXPECT_EQ(wait_exit(pid, 60s), 2);
  const std::string err = testing::slurp(dir.path / "err");
  EXPECT_NE(err.find("cannot open input 'keyboard': no terminal"), std::string::npos) << err;
  EXPECT_NE(err.find("[MD0903]"), std::string::npos) << err;
  EXPECT_FALSE(std::filesystem::exists(dir.path / "rec.ndjson"))
      << "no recording on a failed start";
}

}  // namespace
}  // namespace mdesc::live
