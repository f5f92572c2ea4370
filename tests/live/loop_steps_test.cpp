// The pure steps of a loop cycle (src/live/loop_steps.hpp), without a clock, input or arm.
#include "live/loop_steps.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace mdesc::live::detail {
namespace {

using namespace std::chrono_literals;

const Clock::time_point kStart = Clock::time_point{} + 1000s;

TEST(LiveLoopSteps, WakeOnTimeRunsItsOwnDeadline) {
  const Wake w = wake_at(kStart, 10ms, 100, 7, kStart + 70ms + 2ms);
  EXPECT_EQ(w.index, 7u);
  EXPECT_EQ(w.skipped, 0u);
  EXPECT_NEAR(w.lateness, 0.002, 1e-12);
  EXPECT_NEAR(w.t, 0.07, 1e-12);
  EXPECT_EQ(w.now, kStart + 72ms);
}

TEST(LiveLoopSteps, EarlyWakeHasNoLateness) {
  const Wake w = wake_at(kStart, 10ms, 100, 3, kStart + 25ms);  // a signal woke it
  EXPECT_EQ(w.index, 3u);
  EXPECT_EQ(w.lateness, 0.0);
}

TEST(LiveLoopSteps, WakeLateByPeriodsSkipsTheDeadlinesItMissed) {
  // Due at 20 ms, woke at 55 ms: 35 ms late, three whole periods passed.
  const Wake w = wake_at(kStart, 10ms, 100, 2, kStart + 55ms);
  EXPECT_EQ(w.skipped, 3u);
  EXPECT_EQ(w.index, 5u);
  EXPECT_NEAR(w.lateness, 0.035, 1e-12);  // against the deadline it was due at
  EXPECT_NEAR(w.t, 0.05, 1e-12);
  // Exactly one period late skips one.
  EXPECT_EQ(wake_at(kStart, 10ms, 100, 2, kStart + 30ms).skipped, 1u);
  EXPECT_EQ(wake_at(kStart, 10ms, 100, 2, kStart + 29ms).skipped, 0u);
}

TEST(LiveLoopSteps, RequestedIsZeroUntilACommandIsLatched) {
  InputPoll poll;
  poll.command.v_B = {0.1, 0, 0};
  EXPECT_EQ(requested_twist(poll).v_B, Eigen::Vector3d::Zero());
  poll.has_command = true;
  EXPECT_EQ(requested_twist(poll).v_B, Eigen::Vector3d(0.1, 0, 0));
}

TEST(LiveLoopSteps, HealthMeasuresSilenceAndPoseAgeFromNow) {
  InputPoll poll;
  poll.state = InputState::kActive;
  poll.last_heard = kStart + 100ms;
  ArmState arm;
  arm.link = ArmLink::kOk;
  arm.stamp = kStart + 250ms;
  const CycleHealth h = cycle_health(poll, arm, Twist::zero(), kStart + 400ms, 0.004, false);
  EXPECT_EQ(h.input, InputState::kActive);
  EXPECT_NEAR(h.input_silence, 0.3, 1e-12);
  EXPECT_NEAR(h.pose_age, 0.15, 1e-12);
  EXPECT_EQ(h.lateness, 0.004);
  EXPECT_FALSE(h.input_invalid);
  EXPECT_TRUE(h.pose_finite);
  EXPECT_FALSE(h.stopping);
  EXPECT_TRUE(pose_known(h));
}

TEST(LiveLoopSteps, NonFiniteRequestOrPoseIsSeen) {
  InputPoll poll;
  ArmState arm;
  arm.link = ArmLink::kOk;
  Twist bad;
  bad.w_B.z() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(cycle_health(poll, arm, bad, kStart, 0, false).input_invalid);
  poll.invalid = true;
  EXPECT_TRUE(cycle_health(poll, arm, Twist::zero(), kStart, 0, false).input_invalid);
  arm.pose.p_BE.x() = std::numeric_limits<double>::infinity();
  const CycleHealth h = cycle_health(poll, arm, Twist::zero(), kStart, 0, true);
  EXPECT_FALSE(h.pose_finite);
  EXPECT_FALSE(pose_known(h));
  EXPECT_TRUE(h.stopping);
}

TEST(LiveLoopSteps, NoPoseIsKnownWhileTheArmIsWaiting) {
  ArmState arm;  // kWaiting, a finite default pose
  const CycleHealth h = cycle_health(InputPoll{}, arm, Twist::zero(), kStart, 0, false);
  EXPECT_TRUE(h.pose_finite);
  EXPECT_FALSE(pose_known(h));
}

TEST(LiveLoopSteps, SafeCommandIsZeroUnderAFaultAndClampedOtherwise) {
  SafetyOptions safety;
  safety.max_linear = 0.2;
  Twist fast;
  fast.v_B = {0.3, 0.4, 0};  // 0.5 m/s
  SafeCommand c = safe_command(fast, FaultSet{}, safety);
  EXPECT_TRUE(c.clamped);
  EXPECT_NEAR(c.twist.v_B.norm(), 0.2, 1e-12);
  EXPECT_NEAR(c.twist.v_B.x() / c.twist.v_B.y(), 0.75, 1e-12);  // direction kept
  FaultSet faults;
  faults.set(Fault::kInputSilent);
  c = safe_command(fast, faults, safety);
  EXPECT_FALSE(c.clamped);
  EXPECT_EQ(c.twist.v_B, Eigen::Vector3d::Zero());
  Twist slow;
  slow.v_B = {0.1, 0, 0};
  c = safe_command(slow, FaultSet{}, safety);
  EXPECT_FALSE(c.clamped);
  EXPECT_EQ(c.twist.v_B, slow.v_B);
}

TEST(LiveLoopSteps, GripperOnlyOnALinkedArmThatIsNotStopping) {
  EXPECT_TRUE(gripper_usable(ArmLink::kOk, FaultSet{}));
  FaultSet other;
  other.set(Fault::kInputSilent);  // zeroes the velocity, leaves the gripper alone
  EXPECT_TRUE(gripper_usable(ArmLink::kOk, other));
  FaultSet stopping;
  stopping.set(Fault::kStopRequested);
  EXPECT_FALSE(gripper_usable(ArmLink::kOk, stopping));
  EXPECT_FALSE(gripper_usable(ArmLink::kWaiting, FaultSet{}));
  EXPECT_FALSE(gripper_usable(ArmLink::kLost, FaultSet{}));
}

TEST(LiveLoopSteps, CountCycleCountsZeroedClampedAndEachFault) {
  LoopReport r;
  count_cycle(r, FaultSet{}, true);
  FaultSet two;
  two.set(Fault::kArmLost);
  two.set(Fault::kOverrun);
  count_cycle(r, two, false);
  EXPECT_EQ(r.cycles, 2u);
  EXPECT_EQ(r.zeroed_cycles, 1u);
  EXPECT_EQ(r.clamped_cycles, 1u);
  EXPECT_EQ(r.fault_cycles[static_cast<std::size_t>(Fault::kArmLost)], 1u);
  EXPECT_EQ(r.fault_cycles[static_cast<std::size_t>(Fault::kOverrun)], 1u);
  EXPECT_EQ(r.fault_cycles[static_cast<std::size_t>(Fault::kInputLost)], 0u);
}

TEST(LiveLoopSteps, StopSequenceKeepsTheFirstReasonAndRunsTheStopCycles) {
  LoopReport r;
  StopSequence s(2);
  EXPECT_FALSE(s.stopping());
  EXPECT_FALSE(s.end_cycle());  // running: never the last
  s.begin(StopReason::kInputEnded, "end of file", r);
  s.begin(StopReason::kSinkFailed, "disk full", r);  // already stopping: ignored
  EXPECT_TRUE(s.stopping());
  EXPECT_EQ(r.reason, StopReason::kInputEnded);
  EXPECT_EQ(r.detail, "end of file");
  EXPECT_FALSE(s.end_cycle());  // the cycle that stopped, then two zero cycles
  EXPECT_FALSE(s.end_cycle());
  EXPECT_TRUE(s.end_cycle());
}

TEST(LiveLoopSteps, StopSequenceKeepsAnEarlierDetailAndTreatsNegativeCyclesAsNone) {
  LoopReport r;
  r.detail = "set before";
  StopSequence s(-5);
  s.begin(StopReason::kDuration, "later", r);
  EXPECT_EQ(r.reason, StopReason::kDuration);
  EXPECT_EQ(r.detail, "set before");
  EXPECT_TRUE(s.end_cycle());
}

}  // namespace
}  // namespace mdesc::live::detail
