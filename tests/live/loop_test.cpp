// The fixed-rate loop: rate, latching, safety rules, clamps, stop paths, statistics.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>

#include <nlohmann/json.hpp>
#include <thread>

#include "live_test_support.hpp"
#include "mdesc/live/record.hpp"
#include "mdesc/live/signal.hpp"

namespace mdesc::live {
namespace {

using namespace std::chrono_literals;
using testing::KeepingSink;
using testing::MovingEngine;
using testing::Pipe;
using testing::ScriptedArm;

/// An input whose poll result is set by the test.
class ScriptedInput : public Input {
 public:
  std::string describe() const override { return "scripted"; }
  void poll(Clock::time_point now, InputPoll& out) override {
    out.state = state;
    out.has_command = true;
    out.command = command;
    out.last_heard = silent ? Clock::time_point{} : now;
    if (!events.empty()) {
      out.events = events;
      events.clear();
    }
  }
  InputState state = InputState::kActive;
  Twist command;
  bool silent = false;
  std::vector<OperatorEvent> events;
};

Twist twist(double vx, double vy = 0, double vz = 0) {
  Twist v;
  v.v_B = {vx, vy, vz};
  return v;
}

LoopReport run(Input& in, Arm& arm, IntentionEngine& engine, CycleSink& sink, const LoopOptions& o,
               const std::atomic<int>& stop) {
  CycleSink* sinks[] = {&sink};
  return run_loop(in, arm, engine, sinks, o, stop);
}

/// The parts of one loop run: a scripted input commanding 0.1 m/s, a scripted arm, the test
/// engine and a keeping sink.
template <class Engine = MovingEngine>
struct Rig {
  Rig() { in.command = twist(0.1); }
  LoopReport run(const LoopOptions& o = {}) { return run(o, stop); }
  LoopReport run(const LoopOptions& o, const std::atomic<int>& flag) {
    return live::run(in, arm, engine, sink, o, flag);
  }
  ScriptedInput in;
  ScriptedArm arm;
  Engine engine;
  KeepingSink sink;
  std::atomic<int> stop{0};
};

TEST(LiveLoop, RunsAtTheFixedRateOnNominalTimes) {
  Rig rig;
  rig.in.command = twist(0.05);
  LoopOptions o;
  o.rate_hz = 200;
  o.duration = 0.25;
  o.stop_cycles = 2;
  const auto begin = Clock::now();
  const LoopReport r = rig.run(o);
  const double wall = std::chrono::duration<double>(Clock::now() - begin).count();

  EXPECT_EQ(r.reason, StopReason::kDuration);
  // Every cycle runs on its nominal time, an exact multiple of the period: a cycle that wakes
  // late keeps its deadline's t, and deadlines it was too late for are skipped, never burst.
  ASSERT_EQ(rig.sink.cycles.size(), r.cycles);
  std::uint64_t prev = 0;
  for (const auto& c : rig.sink.cycles) {
    EXPECT_DOUBLE_EQ(c.rec.input.t, static_cast<double>(c.rec.index) / 200.0);
    if (c.ordinal > 0) {
      EXPECT_GT(c.rec.index, prev);
    }
    prev = c.rec.index;
  }
  // Each deadline either ran or was counted as missed: nothing is lost from the accounting.
  const std::uint64_t last = rig.sink.cycles.back().rec.index;
  EXPECT_EQ(r.cycles + r.missed_deadlines, last + 1);
  // 0 .. 0.25 s at 200 Hz is 50 cycles, then the first at t >= 0.25 starts the stop, and two
  // stop cycles follow: the last deadline is 52 when none was skipped. A loaded machine may
  // skip some around the end (at most a few tenths of a second of them), never fewer.
  std::size_t stopping = 0;
  for (const auto& c : rig.sink.cycles) stopping += c.rec.input.t >= 0.25 ? 1 : 0;
  EXPECT_EQ(stopping, 3u) << "the stop starts at the first cycle past the duration";
  EXPECT_GE(last, 52u);
  EXPECT_LE(last, 52u + 100u);
  // Never ahead of the deadlines (the run took at least up to its last one); behind them only
  // as much as a loaded machine delays wake-ups.
  EXPECT_GE(wall, static_cast<double>(last) / 200.0);
  EXPECT_LT(wall, static_cast<double>(last) / 200.0 + 1.0);
  EXPECT_LE(r.cycles, 53u) << "late cycles skip deadlines, they never burst to catch up";
  EXPECT_EQ(r.work.count, r.cycles);
  EXPECT_EQ(r.jitter.count, r.cycles);
  EXPECT_LE(r.work.p50, r.work.p99);
  EXPECT_LE(r.work.p99, r.work.max + 1e-6);
  // One command per cycle, the last ones zero (stop cycles), and the arm stopped at the end.
  ASSERT_EQ(rig.arm.commands.size(), r.cycles);
  EXPECT_TRUE(rig.arm.commands.back().is_zero());
  // A loaded machine may zero a late cycle (overrun); every other cycle moves.
  const auto& good = rig.sink.first_without_fault();
  EXPECT_FALSE(rig.arm.commands[good.ordinal].is_zero());
  EXPECT_GE(rig.arm.stops, 1);
  EXPECT_EQ(good.rec.intention.action, "move");
}

TEST(LiveLoop, ClampsKeepTheDirection) {
  Rig rig;
  rig.in.command = twist(3.0, 4.0);  // 5 m/s
  rig.in.command.w_B = {0, 0, 2.0};
  LoopOptions o;
  o.duration = 0.05;
  o.safety.max_lateness = 1.0;  // about clamps: a loaded machine must not zero every cycle
  o.safety.max_linear = 0.5;
  o.safety.max_angular = 0.25;
  const LoopReport r = rig.run(o);
  const auto& good = rig.sink.first_without_fault();
  const Twist& v = rig.arm.commands[good.ordinal];
  EXPECT_NEAR(v.v_B.x(), 0.3, 1e-12);
  EXPECT_NEAR(v.v_B.y(), 0.4, 1e-12);
  EXPECT_NEAR(v.w_B.z(), 0.25, 1e-12);
  EXPECT_TRUE(good.rec.clamped);
  EXPECT_GE(r.clamped_cycles, 1u);
  // The engine and the recording see what was sent, not what was asked.
  EXPECT_NEAR(good.rec.input.velocity.v_B.norm(), 0.5, 1e-12);
  EXPECT_NEAR(good.rec.requested.v_B.norm(), 5.0, 1e-12);
}

/// Runs cycles with a good command, flips `fault` on at cycle 5, and returns what was sent.
struct FaultRun {
  std::vector<Twist> sent;
  std::vector<FaultSet> faults;
};

template <class Flip>
FaultRun run_with_fault_at_5(Flip flip, LoopOptions o = {}) {
  Rig rig;
  rig.sink.each = [&](const testing::KeptCycle& c) {
    if (c.ordinal == 4) flip(rig.in, rig.arm);
    return true;
  };
  o.duration = 0.1;
  o.safety.max_lateness = 1.0;  // about other faults: a loaded machine must not add overruns
  rig.run(o);
  FaultRun fr;
  fr.sent = rig.arm.commands;
  for (const auto& c : rig.sink.cycles) fr.faults.push_back(c.rec.faults);
  return fr;
}

void expect_zero_from_cycle_5(const FaultRun& fr, Fault expected) {
  ASSERT_GE(fr.sent.size(), 8u);
  for (std::size_t i = 0; i < 5; ++i) EXPECT_FALSE(fr.sent[i].is_zero()) << "cycle " << i;
  // The cycle right after the fault appeared already commands zero.
  for (std::size_t i = 5; i < fr.sent.size(); ++i) {
    EXPECT_TRUE(fr.sent[i].is_zero()) << "cycle " << i;
    EXPECT_TRUE(fr.faults[i].has(expected)) << "cycle " << i << " lacks " << to_string(expected);
  }
}

TEST(LiveLoop, InputLostZeroesWithinOneCycle) {
  expect_zero_from_cycle_5(
      run_with_fault_at_5([](ScriptedInput& in, ScriptedArm&) { in.state = InputState::kLost; }),
      Fault::kInputLost);
}

TEST(LiveLoop, SilentInputZeroesAfterTheTimeout) {
  expect_zero_from_cycle_5(
      run_with_fault_at_5([](ScriptedInput& in, ScriptedArm&) { in.silent = true; }),
      Fault::kInputSilent);
}

TEST(LiveLoop, NonFiniteInputZeroes) {
  expect_zero_from_cycle_5(run_with_fault_at_5([](ScriptedInput& in, ScriptedArm&) {
                             in.command.w_B.y() = std::numeric_limits<double>::quiet_NaN();
                           }),
                           Fault::kInputInvalid);
}

TEST(LiveLoop, ArmLostOrStaleZeroes) {
  expect_zero_from_cycle_5(
      run_with_fault_at_5([](ScriptedInput&, ScriptedArm& arm) { arm.link = ArmLink::kLost; }),
      Fault::kArmLost);
  expect_zero_from_cycle_5(
      run_with_fault_at_5([](ScriptedInput&, ScriptedArm& arm) { arm.stale = true; }),
      Fault::kArmLost);
}

TEST(LiveLoop, NonFinitePoseIsNeverRecorded) {
  Rig rig;
  rig.arm.pose.p_BE.x() = std::numeric_limits<double>::infinity();
  LoopOptions o;
  o.duration = 0.03;
  rig.run(o);
  for (const auto& c : rig.sink.cycles) {
    EXPECT_FALSE(c.rec.pose_valid);
    EXPECT_TRUE(c.rec.faults.has(Fault::kArmLost));
  }
  EXPECT_EQ(rig.engine.steps, 0);
  for (const auto& v : rig.arm.commands) EXPECT_TRUE(v.is_zero());
}

TEST(LiveLoop, WaitsForTheFirstPoseWithZeroVelocity) {
  Rig rig;
  rig.arm.link = ArmLink::kWaiting;
  rig.sink.each = [&](const testing::KeptCycle& c) {
    if (c.ordinal == 2) rig.arm.link = ArmLink::kOk;
    return true;
  };
  LoopOptions o;
  o.duration = 0.06;
  o.safety.max_lateness = 1.0;
  rig.run(o);
  ASSERT_GE(rig.arm.commands.size(), 5u);
  for (int i = 0; i < 3; ++i) {
    EXPECT_TRUE(rig.arm.commands[i].is_zero());
    EXPECT_TRUE(rig.sink.cycles[i].rec.faults.has(Fault::kArmWaiting));
    EXPECT_FALSE(rig.sink.cycles[i].rec.pose_valid);
  }
  EXPECT_FALSE(rig.arm.commands[3].is_zero());
}

/// An engine that stalls once, long enough for the next deadline to pass.
class StallingEngine : public MovingEngine {
 public:
  Intention step(const CycleInput& in) override {
    if (steps == 3) std::this_thread::sleep_for(45ms);
    return MovingEngine::step(in);
  }
};

TEST(LiveLoop, BadlyOverrunCycleIsZeroedAndDeadlinesAreSkipped) {
  Rig<StallingEngine> rig;
  LoopOptions o;
  o.duration = 0.15;
  o.safety.max_lateness = 0.02;
  const LoopReport r = rig.run(o);
  EXPECT_GE(r.overruns, 1u);
  EXPECT_GE(r.missed_deadlines, 3u);
  // The cycle after the stall woke > 20 ms late: zero, then normal again.
  const auto late = std::find_if(rig.sink.cycles.begin(), rig.sink.cycles.end(),
                                 [](const auto& c) { return c.rec.faults.has(Fault::kOverrun); });
  ASSERT_NE(late, rig.sink.cycles.end());
  EXPECT_GT(late->rec.lateness, 0.02);
  EXPECT_TRUE(late->rec.input.velocity.is_zero());
  EXPECT_GT(late->rec.index, 4u);  // it skipped deadlines instead of bursting
  const auto next = std::next(late);
  ASSERT_NE(next, rig.sink.cycles.end());
  EXPECT_FALSE(next->rec.input.velocity.is_zero());
  EXPECT_GT(r.jitter.max, 0.02);
}

TEST(LiveLoop, StopFlagEndsWithZeroCycles) {
  Rig rig;
  Clock::time_point raised;
  rig.sink.each = [&](const testing::KeptCycle& c) {
    if (c.ordinal == 10) {
      raised = Clock::now();
      rig.stop.store(SIGTERM);
    }
    return true;
  };
  LoopOptions o;
  o.stop_cycles = 3;
  o.safety.max_lateness = 1.0;
  const LoopReport r = rig.run(o);
  EXPECT_EQ(r.reason, StopReason::kStopFlag);
  EXPECT_EQ(r.signal, SIGTERM);
  ASSERT_EQ(rig.sink.cycles.size(), 15u);  // 0..10, then the stop cycle and 3 more
  EXPECT_FALSE(rig.sink.cycles[10].rec.input.velocity.is_zero());
  for (std::size_t i = 11; i < 15; ++i) {
    EXPECT_TRUE(rig.sink.cycles[i].rec.input.velocity.is_zero());
    EXPECT_TRUE(rig.sink.cycles[i].rec.faults.has(Fault::kStopRequested));
  }
  // Zero reached the arm within one period of the request.
  EXPECT_LT(std::chrono::duration<double>(rig.sink.cycles[11].when - raised).count(), 0.02);
}

TEST(LiveLoop, SigintThroughSignalStopInterruptsTheSleep) {
  Rig rig;
  SignalStop signals;
  Clock::time_point sent;
  std::thread killer([&] {
    // Blocked here, so the kernel delivers the signal to the loop's thread.
    sigset_t set;
    sigemptyset(&set);
    sigaddset(&set, SIGINT);
    pthread_sigmask(SIG_BLOCK, &set, nullptr);
    std::this_thread::sleep_for(60ms);
    sent = Clock::now();
    ::kill(::getpid(), SIGINT);
  });
  LoopOptions o;
  o.rate_hz = 10;  // long sleeps: only an interrupted sleep can react in time
  o.stop_cycles = 0;
  const LoopReport r = rig.run(o, signals.flag());
  killer.join();
  EXPECT_EQ(r.reason, StopReason::kStopFlag);
  EXPECT_EQ(r.signal, SIGINT);
  ASSERT_GE(rig.sink.cycles.size(), 2u);
  const auto& last = rig.sink.cycles.back();
  EXPECT_TRUE(last.rec.input.velocity.is_zero());
  EXPECT_TRUE(rig.arm.commands.back().is_zero());
  // Far sooner than the 100 ms period: the handler cut the sleep short.
  EXPECT_LT(std::chrono::duration<double>(last.when - sent).count(), 0.02);
}

TEST(LiveLoop, InputEndStopsTheLoop) {
  Rig rig;
  rig.sink.each = [&](const testing::KeptCycle& c) {
    if (c.ordinal == 3) rig.in.state = InputState::kEnded;
    return true;
  };
  LoopOptions o;
  o.stop_cycles = 1;
  const LoopReport r = rig.run(o);
  EXPECT_EQ(r.reason, StopReason::kInputEnded);
  EXPECT_EQ(r.cycles, 6u);
  EXPECT_TRUE(rig.arm.commands[4].is_zero());
}

class ThrowingEngine : public IntentionEngine {
 public:
  Intention step(const CycleInput&) override { throw std::runtime_error("engine broke"); }
};

TEST(LiveLoop, ExceptionsStopTheArmAndAreReported) {
  Rig<ThrowingEngine> rig;
  const LoopReport r = rig.run();
  EXPECT_EQ(r.reason, StopReason::kException);
  EXPECT_EQ(r.detail, "engine broke");
  EXPECT_GE(rig.arm.stops, 1);
}

class FailingSink : public CycleSink {
 public:
  bool on_cycle(const CycleRecord&) override { return ++seen_ <= 2; }
  std::string error() const override { return "disk full"; }

 private:
  int seen_ = 0;
};

TEST(LiveLoop, FailingSinkStopsSafely) {
  ScriptedInput in;
  in.command = twist(0.1);
  ScriptedArm arm;
  MovingEngine engine;
  FailingSink sink;
  std::atomic<int> stop{0};
  LoopOptions o;
  o.stop_cycles = 2;
  const LoopReport r = run(in, arm, engine, sink, o, stop);
  EXPECT_EQ(r.reason, StopReason::kSinkFailed);
  EXPECT_EQ(r.detail, "disk full");
  EXPECT_EQ(r.cycles, 5u);
  EXPECT_TRUE(arm.commands.back().is_zero());
}

TEST(LiveLoop, EventsReachTheEngineTheGripperAndTheRecord) {
  Rig rig;
  rig.sink.each = [&](const testing::KeptCycle& c) {
    if (c.ordinal == 1) rig.in.events = {OperatorEvent::kGrasp, OperatorEvent::kRelease};
    return true;
  };
  LoopOptions o;
  o.duration = 0.05;
  rig.run(o);
  ASSERT_GE(rig.sink.cycles.size(), 3u);
  EXPECT_THAT(rig.sink.cycles[2].events,
              ::testing::ElementsAre(OperatorEvent::kGrasp, OperatorEvent::kRelease));
  EXPECT_EQ(rig.sink.cycles[2].rec.intention.commit, "move");
  EXPECT_THAT(rig.arm.grips, ::testing::ElementsAre(GripperCommand::kClose, GripperCommand::kOpen));
}

/// The faults of `h` under `safety` (default: the default rules).
FaultSet faults_of(const CycleHealth& h, const SafetyOptions& safety = {}) {
  return assess_faults(h, safety);
}

FaultSet only(Fault f) {
  FaultSet s;
  s.set(f);
  return s;
}

TEST(LiveFaults, EachRuleOfTheSafetyOptions) {
  EXPECT_FALSE(faults_of({}).any());  // a healthy cycle
  EXPECT_EQ(faults_of({.input = InputState::kLost}), only(Fault::kInputLost));
  // An input that ended counts as lost; it is not also silent.
  EXPECT_EQ(faults_of({.input = InputState::kEnded, .input_silence = 9}), only(Fault::kInputLost));
  EXPECT_EQ(faults_of({.input_silence = 0.51}), only(Fault::kInputSilent));
  EXPECT_FALSE(faults_of({.input_silence = 0.5}).any());
  EXPECT_FALSE(faults_of({.input_silence = 9}, {.input_timeout = 0}).any());  // 0: never
  EXPECT_EQ(faults_of({.input_invalid = true}), only(Fault::kInputInvalid));
  // Waiting for the first pose is not a lost arm, whatever the pose holds.
  EXPECT_EQ(faults_of({.arm = ArmLink::kWaiting, .pose_finite = false, .pose_age = 9}),
            only(Fault::kArmWaiting));
  EXPECT_EQ(faults_of({.arm = ArmLink::kLost}), only(Fault::kArmLost));
  EXPECT_EQ(faults_of({.pose_finite = false}), only(Fault::kArmLost));
  EXPECT_EQ(faults_of({.pose_age = 0.51}), only(Fault::kArmLost));
  EXPECT_FALSE(faults_of({.pose_age = 9}, {.arm_timeout = 0}).any());
  EXPECT_EQ(faults_of({.lateness = 0.031}), only(Fault::kOverrun));
  EXPECT_FALSE(faults_of({.lateness = 0.03}).any());
  EXPECT_EQ(faults_of({.stopping = true}), only(Fault::kStopRequested));
}

TEST(LiveFaults, SeveralHoldAtOnce) {
  const FaultSet f = faults_of(
      {.input = InputState::kLost, .input_invalid = true, .arm = ArmLink::kLost, .stopping = true});
  EXPECT_TRUE(f.has(Fault::kInputLost));
  EXPECT_TRUE(f.has(Fault::kInputInvalid));
  EXPECT_TRUE(f.has(Fault::kArmLost));
  EXPECT_TRUE(f.has(Fault::kStopRequested));
  EXPECT_FALSE(f.has(Fault::kInputSilent));
  EXPECT_FALSE(f.has(Fault::kOverrun));
}

TEST(LiveLoop, RejectsABadRate) {
  Rig rig;
  rig.in.command = Twist::zero();
  LoopOptions o;
  o.rate_hz = 0;
  const LoopReport r = rig.run(o);
  EXPECT_EQ(r.reason, StopReason::kException);
  EXPECT_EQ(r.cycles, 0u);
  EXPECT_GE(rig.arm.stops, 1);
}

TEST(LiveSimArm, IntegratesInsideItsWorkspaceWithLimits) {
  SimArmOptions o;
  o.start.p_BE = {0.2, 0.0, 0.4};
  o.workspace = Eigen::AlignedBox3d(Eigen::Vector3d(-1, -1, 0), Eigen::Vector3d(1, 1, 0.45));
  o.max_linear = 0.1;
  auto arm = make_sim_arm(o);
  ArmState s;
  const auto now = Clock::now();
  arm->read(0.0, now, s);
  EXPECT_EQ(s.link, ArmLink::kOk);
  EXPECT_TRUE(s.pose.p_BE.isApprox(Eigen::Vector3d(0.2, 0, 0.4)));
  Twist v;
  v.v_B = {0.05, 0, 0};
  v.w_B = {0, 0, 0.5};
  arm->command(v, 0.0);
  arm->read(1.0, now, s);  // 1 s later: x + 0.05 m, yaw 0.5 rad
  EXPECT_NEAR(s.pose.p_BE.x(), 0.25, 1e-12);
  EXPECT_NEAR(Eigen::AngleAxisd(s.pose.q_BE).angle(), 0.5, 1e-12);
  // 1 m/s up is limited to 0.1 m/s and stops at the ceiling (0.45 m).
  v = Twist::zero();
  v.v_B = {0, 0, 1.0};
  arm->command(v, 1.0);
  arm->read(1.2, now, s);
  EXPECT_NEAR(s.pose.p_BE.z(), 0.42, 1e-12);
  arm->read(3.0, now, s);
  EXPECT_NEAR(s.pose.p_BE.z(), 0.45, 1e-12);
  arm->gripper(GripperCommand::kClose);
  arm->read(3.5, now, s);
  EXPECT_NEAR(s.gripper_closure, 0.5, 1e-12);
  arm->stop();
  arm->read(4.0, now, s);
  EXPECT_NEAR(s.pose.p_BE.z(), 0.45, 1e-12);
  EXPECT_NEAR(s.gripper_closure, 1.0, 1e-12);
}

TEST(LiveStats, HistogramPercentiles) {
  LatencyHistogram h(0.01, 1e-6);
  for (int i = 1; i <= 1000; ++i) h.add(i * 1e-6);  // 1 .. 1000 us
  h.add(0.5);                                       // beyond the range
  const TimingStats s = h.summary();
  EXPECT_EQ(s.count, 1001u);
  EXPECT_NEAR(s.p50, 501e-6, 1.1e-6);
  EXPECT_NEAR(s.p99, 991e-6, 1.1e-6);
  EXPECT_DOUBLE_EQ(s.max, 0.5);
  EXPECT_NEAR(s.mean, (500.5e-3 + 0.5) / 1001, 1e-9);
  LatencyHistogram empty;
  EXPECT_EQ(empty.summary().count, 0u);
  EXPECT_EQ(empty.summary().p99, 0.0);
}

}  // namespace
}  // namespace mdesc::live
