#pragma once
// Helpers shared by the live tests: scripted parts, a sink that keeps every cycle, pipes and
// temporary folders, and bounded waiting (no fixed sleeps where polling works).

#include <fcntl.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "mdesc/live/loop.hpp"

namespace mdesc::live::testing {

/// The trivial engine of the tests: names "move" while the commanded velocity is non-zero, and
/// commits to it on a grasp, so that intentions and commits can be checked end to end.
class MovingEngine : public IntentionEngine {
 public:
  Intention step(const CycleInput& in) override {
    ++steps;
    Intention out;
    if (!in.velocity.is_zero()) {
      out.action = "move";
      out.p = 1.0;
    }
    for (const auto e : in.events) {
      if (e == OperatorEvent::kGrasp) out.commit = "move";
    }
    return out;
  }
  int steps = 0;
};

/// A copy of a CycleRecord that outlives the cycle (events and notices copied).
struct KeptCycle {
  CycleRecord rec;
  std::size_t ordinal = 0;  ///< position among the kept cycles (indices skip missed deadlines)
  std::vector<OperatorEvent> events;
  std::vector<std::string> notices;
  Clock::time_point when;
};

/// Keeps every cycle; optionally runs a callback per cycle (on the loop's thread).
class KeepingSink : public CycleSink {
 public:
  bool on_cycle(const CycleRecord& c) override {
    KeptCycle k{c,
                cycles.size(),
                {c.input.events.begin(), c.input.events.end()},
                {c.notices.begin(), c.notices.end()},
                Clock::now()};
    k.rec.input.events = {};
    k.rec.notices = {};
    cycles.push_back(std::move(k));
    if (each) return each(cycles.back());
    return true;
  }
  /// The first cycle that no safety rule zeroed (a late cycle on a loaded machine may be).
  const KeptCycle& first_without_fault() const {
    static const KeptCycle kNone{};
    for (const auto& c : cycles) {
      if (!c.rec.faults.any()) return c;
    }
    ADD_FAILURE() << "every cycle had a fault";
    return kNone;
  }
  std::vector<KeptCycle> cycles;
  std::function<bool(const KeptCycle&)> each;
};

/// An arm that remembers what it was told; its state is scripted by the test.
class ScriptedArm : public Arm {
 public:
  std::string describe() const override { return "scripted"; }
  void read(double, Clock::time_point now, ArmState& out) override {
    out.link = link;
    out.pose = pose;
    out.stamp = stale ? Clock::time_point{} : now;
    out.detail.clear();
  }
  void command(const Twist& v, double) override { commands.push_back(v); }
  void gripper(GripperCommand c) override { grips.push_back(c); }
  void stop() override { ++stops; }

  ArmLink link = ArmLink::kOk;
  bool stale = false;
  Pose pose;
  std::vector<Twist> commands;
  std::vector<GripperCommand> grips;
  int stops = 0;
};

/// A pipe whose read end feeds an ndjson input.
struct Pipe {
  int read_fd = -1, write_fd = -1;
  Pipe() {
    int fds[2];
    if (::pipe2(fds, O_CLOEXEC) == 0) {
      read_fd = fds[0];
      write_fd = fds[1];
    }
  }
  ~Pipe() {
    close_write();
    if (read_fd >= 0) ::close(read_fd);
  }
  bool write(const std::string& s) const {
    return ::write(write_fd, s.data(), s.size()) == static_cast<ssize_t>(s.size());
  }
  void close_write() {
    if (write_fd >= 0) ::close(write_fd);
    write_fd = -1;
  }
};

/// A pseudo-terminal with both sides held open: the slave too, so the master never sees EIO
/// while a process opens and closes the slave (spacenavd reopening it, a child exiting).
struct PtyPair {
  int master = -1, slave = -1;
  std::string slave_path;
  PtyPair() {
    master = ::posix_openpt(O_RDWR | O_NOCTTY | O_CLOEXEC);
    if (master < 0 || ::grantpt(master) != 0 || ::unlockpt(master) != 0) return;
    slave_path = ::ptsname(master);
    slave = ::open(slave_path.c_str(), O_RDWR | O_NOCTTY | O_CLOEXEC);
  }
  ~PtyPair() {
    if (slave >= 0) ::close(slave);
    if (master >= 0) ::close(master);
  }
  PtyPair(const PtyPair&) = delete;
  PtyPair& operator=(const PtyPair&) = delete;
  bool ok() const { return slave >= 0; }
};

/// A fresh folder under the system temp dir, removed at the end.
struct TempDir {
  std::filesystem::path path;
  TempDir() {
    std::string tmpl = (std::filesystem::temp_directory_path() / "mdesc-live-XXXXXX").string();
    if (::mkdtemp(tmpl.data())) path = tmpl;
  }
  ~TempDir() {
    std::error_code ec;
    if (!path.empty()) std::filesystem::remove_all(path, ec);
  }
};

inline std::vector<std::string> read_lines(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  return lines;
}

/// Polls `done` every `step` until it holds or `timeout` passes; returns its last value.
inline bool wait_until(const std::function<bool()>& done, std::chrono::milliseconds timeout,
                       std::chrono::milliseconds step = std::chrono::milliseconds(5)) {
  const auto end = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < end) {
    if (done()) return true;
    std::this_thread::sleep_for(step);
  }
  return done();
}

}  // namespace mdesc::live::testing
