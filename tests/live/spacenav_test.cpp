// End to end through a real spacenavd (Debian package) fed by an emulated serial Magellan
// SpaceMouse on a pseudo-terminal (protocol: MagellanEmulator): pty -> spacenavd -> libspnav -> the
// loop -> the sim arm. Skips when spacenavd or the libspnav backend is missing.
#include <fcntl.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <poll.h>
#include <termios.h>

#include <array>
#include <atomic>
#include <mutex>
#include <thread>

#include "live_test_support.hpp"
#include "process.hpp"
#include "support/paths.hpp"
#include "support/process.hpp"

namespace mdesc::live {
namespace {

using namespace std::chrono_literals;
using testing::Child;
using testing::KeepingSink;
using testing::KeptCycle;
using testing::MovingEngine;
using testing::TempDir;

/// Plays a Magellan SpaceMouse on the master side of a pty. spacenavd probes for a Spaceball
/// ("\r@RESET\r", then 2 s), then asks the Magellan version ("vQ\r", answer within 250 ms) and
/// sets the mode ("m3\r"); from then on it reads 'd' motion and 'k' key packets.
class MagellanEmulator {
 public:
  MagellanEmulator() {
    termios t{};
    if (pty_.ok() && ::tcgetattr(pty_.slave, &t) == 0) {
      ::cfmakeraw(&t);
      ::tcsetattr(pty_.slave, TCSANOW, &t);
    }
    thread_ = std::thread([this] { serve(); });
  }
  ~MagellanEmulator() {
    done_ = true;
    if (thread_.joinable()) thread_.join();
  }

  bool ok() const { return pty_.ok(); }
  const std::string& device() const { return pty_.slave_path; }
  /// True once spacenavd has set the mode: it reads motion from now on.
  bool initialised() const { return initialised_; }
  std::string received() {
    std::lock_guard<std::mutex> lock(mu_);
    return received_;
  }

  /// Raw Magellan axes tx ty tz rx ry rz (the device's own signs).
  void send_motion(const std::array<int, 6>& axes) {
    std::string pkt = "d";
    for (const int v : axes) {
      const auto u = static_cast<unsigned>(v + 0x8000) & 0xffffu;
      for (int shift = 12; shift >= 0; shift -= 4) pkt += nibble((u >> shift) & 0xfu);
    }
    write(pkt + "\r");
  }
  /// Buttons 0..11 as a bit mask: 'k' + 3 nibbles, buttons 0-3 first.
  void send_buttons(unsigned mask) {
    write(std::string("k") + nibble(mask & 0xf) + nibble((mask >> 4) & 0xf) +
          nibble((mask >> 8) & 0xf) + "\r");
  }

 private:
  // Each character carries a nibble in its low 4 bits.
  static char nibble(unsigned v) { return "0AB3D56GH9:K<MN?"[v & 0xf]; }

  void write(const std::string& s) {
    std::lock_guard<std::mutex> lock(write_mu_);
    (void)::write(pty_.master, s.data(), s.size());
  }

  void serve() {
    std::string seen;
    while (!done_) {
      pollfd p{pty_.master, POLLIN, 0};
      if (::poll(&p, 1, 10) <= 0 || !(p.revents & POLLIN)) continue;
      char buf[256];
      const ssize_t n = ::read(pty_.master, buf, sizeof buf);
      if (n <= 0) continue;
      seen.append(buf, static_cast<std::size_t>(n));
      {
        std::lock_guard<std::mutex> lock(mu_);
        received_.append(buf, static_cast<std::size_t>(n));
      }
      if (auto q = seen.find("vQ\r"); q != std::string::npos) {
        write("vMagellan Version 6.70 3Dconnexion GmbH 05/11/00\r");
        seen.erase(0, q + 3);
      }
      if (auto m = seen.find("m3\r"); m != std::string::npos) {
        initialised_ = true;
        seen.erase(0, m + 3);
      }
    }
  }

  testing::PtyPair pty_;
  std::thread thread_;
  std::atomic<bool> done_{false}, initialised_{false};
  std::mutex mu_, write_mu_;
  std::string received_;
};

/// Runs the loop on its own thread until stopped.
struct LoopThread {
  LoopThread(Input& in, Arm& arm, IntentionEngine& engine, KeepingSink& sink, LoopOptions o)
      : thread([&, o] {
          CycleSink* sinks[] = {&sink};
          report = run_loop(in, arm, engine, sinks, o, stop);
        }) {}
  ~LoopThread() { finish(); }
  void finish() {
    stop = SIGINT;
    if (thread.joinable()) thread.join();
  }
  std::atomic<int> stop{0};
  LoopReport report;
  std::thread thread;
};

/// A thread-safe view of the kept cycles (the loop thread appends).
struct Cycles {
  std::mutex mu;
  std::vector<KeptCycle> all;
  void attach(KeepingSink& sink) {
    sink.each = [this](const KeptCycle& c) {
      std::lock_guard<std::mutex> lock(mu);
      all.push_back(c);
      return true;
    };
  }
  std::vector<KeptCycle> since(std::size_t from) {
    std::lock_guard<std::mutex> lock(mu);
    return {all.begin() + static_cast<std::ptrdiff_t>(std::min(from, all.size())), all.end()};
  }
  std::size_t size() {
    std::lock_guard<std::mutex> lock(mu);
    return all.size();
  }
};

TEST(LiveSpacenavEndToEnd, RealDaemonCarriesAxesButtonsAndStopsWhenKilled) {
  if (!built_with_spacenav()) GTEST_SKIP() << "built without libspnav (libspnav-dev, libx11-dev)";
  const auto daemon = testing::find_program("spacenavd");
  if (!daemon) GTEST_SKIP() << "spacenavd is not installed (Debian package spacenavd)";

  TempDir dir;
  ASSERT_FALSE(dir.path.empty());
  std::filesystem::create_directory(dir.path / "run");  // spacenavd -d: $CWD/run/spnav.sock
  MagellanEmulator device;
  ASSERT_TRUE(device.ok()) << "no pseudo-terminal";
  std::ofstream(dir.path / "spnavrc") << "serial = " << device.device() << "\n";
  const auto log = dir.path / "spacenavd.log";
  Child spacenavd = Child::spawn({*daemon, "-d", "-c", (dir.path / "spnavrc").string()},
                                 {"DISPLAY="}, dir.path, log);
  ASSERT_TRUE(spacenavd.started());
  const auto sock = dir.path / "run" / "spnav.sock";
  ASSERT_TRUE(testing::wait_until(
      [&] { return device.initialised() && std::filesystem::exists(sock); }, 10s))
      << "spacenavd did not take the device; it wrote:\n"
      << testing::slurp(log) << "\nit sent: " << device.received();

  ::setenv("SPNAV_SOCKET", sock.c_str(), 1);
  InputOptions io;
  io.spacenav.full_scale = 350;
  io.spacenav.shaping.dead_zone = 0;
  io.spacenav.shaping.linear_scale = 0.35;   // v = device units / 1000 (m/s)
  io.spacenav.shaping.angular_scale = 0.35;  // w = device units / 1000 (rad/s)
  auto opened = open_input(InputSpec{InputSpec::Kind::kSpacenav, {}}, io);
  ::unsetenv("SPNAV_SOCKET");
  ASSERT_TRUE(opened) << opened.error().message << "\n" << testing::slurp(log);
  const std::unique_ptr<Input>& input = *opened;
  EXPECT_THAT(input->describe(), ::testing::HasSubstr("spnav.sock"));

  SimArmOptions sim;
  auto arm = make_sim_arm(sim);
  MovingEngine engine;
  KeepingSink sink;
  Cycles cycles;
  cycles.attach(sink);
  LoopOptions o;
  o.safety.max_linear = 1.0;
  o.safety.max_angular = 1.0;
  o.safety.max_lateness = 1.0;  // this test is about the input, not about a loaded machine
  LoopThread loop(*input, *arm, engine, sink, o);

  // Waits for the first cycle whose command satisfies `pred`; returns it.
  auto wait_cycle = [&](std::size_t from, auto pred) -> std::optional<KeptCycle> {
    std::optional<KeptCycle> hit;
    testing::wait_until(
        [&] {
          for (const auto& c : cycles.since(from)) {
            if (pred(c)) {
              hit = c;
              return true;
            }
          }
          return false;
        },
        3s);
    return hit;
  };

  // Magellan raw axes; spacenavd flips z and rz of serial Magellan devices, so libspnav sees
  // (x, y, z, rx, ry, rz) = (100, -50, -200, 10, -20, -30). The knob pushed away from the user
  // (z > 0 for spacenavd) is forward, +x of REP-103.
  std::size_t mark = cycles.size();
  device.send_motion({100, -50, 200, 10, -20, 30});
  auto first = wait_cycle(mark, [](const KeptCycle& c) { return !c.rec.requested.is_zero(); });
  ASSERT_TRUE(first) << testing::slurp(log);
  // vx = z, vy = -x, vz = y; wx = rz, wy = -rx, wz = ry (spacenav_node's mapping), / 1000.
  EXPECT_TRUE(first->rec.requested.v_B.isApprox(Eigen::Vector3d(-0.2, -0.1, -0.05), 1e-12))
      << first->rec.requested.v_B.transpose();
  EXPECT_TRUE(first->rec.requested.w_B.isApprox(Eigen::Vector3d(-0.03, -0.01, -0.02), 1e-12))
      << first->rec.requested.w_B.transpose();

  mark = cycles.size();
  device.send_motion({0, 0, -300, 0, 0, 0});  // away from the user: forward
  auto second = wait_cycle(mark, [](const KeptCycle& c) { return c.rec.requested.v_B.x() > 0; });
  ASSERT_TRUE(second);
  EXPECT_TRUE(second->rec.requested.v_B.isApprox(Eigen::Vector3d(0.3, 0, 0), 1e-12));
  EXPECT_TRUE(second->rec.requested.w_B.isZero());

  // Held still off-centre: no more events, but the latched deflection keeps the arm moving.
  mark = cycles.size();
  ASSERT_TRUE(testing::wait_until([&] { return cycles.size() >= mark + 20; }, 2s));
  for (const auto& c : cycles.since(mark)) {
    EXPECT_DOUBLE_EQ(c.rec.input.velocity.v_B.x(), 0.3);
    EXPECT_FALSE(c.rec.faults.any());
  }

  // Buttons: 0 is grasp, 1 is release (presses only).
  mark = cycles.size();
  device.send_buttons(0x1);
  device.send_buttons(0x0);
  device.send_buttons(0x2);
  device.send_buttons(0x0);
  std::vector<OperatorEvent> events;
  ASSERT_TRUE(testing::wait_until(
      [&] {
        events.clear();
        for (const auto& c : cycles.since(mark))
          events.insert(events.end(), c.events.begin(), c.events.end());
        return events.size() >= 2;
      },
      3s));
  EXPECT_THAT(events, ::testing::ElementsAre(OperatorEvent::kGrasp, OperatorEvent::kRelease));

  // Killing the daemon stops the arm: the first cycle after its death commands zero, and so
  // does every later one.
  mark = cycles.size();
  spacenavd.signal(SIGKILL);
  ASSERT_TRUE(spacenavd.reap(2000ms));
  const auto dead = Clock::now();
  auto stopped =
      wait_cycle(mark, [](const KeptCycle& c) { return c.rec.faults.has(Fault::kInputLost); });
  ASSERT_TRUE(stopped);
  EXPECT_TRUE(stopped->rec.input.velocity.is_zero());
  EXPECT_LT(std::chrono::duration<double>(stopped->when - dead).count(), 0.02);
  ASSERT_TRUE(testing::wait_until([&] { return cycles.size() >= mark + 10; }, 2s));
  const auto after = cycles.since(mark);
  bool lost = false;
  for (const auto& c : after) {
    lost |= c.rec.faults.has(Fault::kInputLost);
    if (lost) {
      EXPECT_TRUE(c.rec.input.velocity.is_zero());
    }
  }
  const Eigen::Vector3d p_end = after.back().rec.input.pose.p_BE;
  EXPECT_TRUE(after[after.size() - 2].rec.input.pose.p_BE.isApprox(p_end));
  loop.finish();
  EXPECT_EQ(loop.report.reason, StopReason::kStopFlag);
}

// No daemon at the socket: the input is refused as a device that does not answer (MD0903),
// naming the socket. A build without libspnav, or a host without the library, says so under the
// same code.
TEST(LiveSpacenav, NoDaemonAtTheSocketIsADeviceThatDoesNotAnswer) {
  TempDir dir;
  const std::string sock = (dir.path / "no-daemon" / "spnav.sock").string();
  ::setenv("SPNAV_SOCKET", sock.c_str(), 1);
  const auto opened = open_input(InputSpec{InputSpec::Kind::kSpacenav, {}}, {});
  ::unsetenv("SPNAV_SOCKET");
  ASSERT_FALSE(opened) << "spacenavd answered at " << sock;
  EXPECT_EQ(opened.error().id, diag::DiagId::DeviceUnavailable);
  if (built_with_spacenav() && opened.error().message.find("cannot load") == std::string::npos) {
    EXPECT_EQ(opened.error().message,
              "cannot connect to spacenavd (" + sock + "); is the daemon running?");
  }
  // The slot of the one libspnav connection was given back: the next try fails the same way.
  ::setenv("SPNAV_SOCKET", sock.c_str(), 1);
  const auto again = open_input(InputSpec{InputSpec::Kind::kSpacenav, {}}, {});
  ::unsetenv("SPNAV_SOCKET");
  ASSERT_FALSE(again);
  EXPECT_EQ(again.error().message, opened.error().message);
}

// libspnav is dlopened by the spacenav input, not linked: the X11 libraries it needs must not
// load (and cost start-up) in every mdesc process. The end-to-end test above shows the loaded
// library still carries the device.
TEST(LiveSpacenav, TheProgramDoesNotLinkLibspnavOrX11) {
  const auto readelf = testing::find_program("readelf");
  if (!readelf) GTEST_SKIP() << "readelf (binutils) is not installed";
  const mdesc::testing::ProcessResult r =
      mdesc::testing::run_process({*readelf, "-d", mdesc::testing::mdesc_binary().string()}, {});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  ASSERT_NE(r.out.find("(NEEDED)"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("libspnav"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("libX11"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace mdesc::live
