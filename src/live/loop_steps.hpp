#pragma once
// The pure steps of one cycle of live::run_loop (loop.cpp): where the cycle stands against its
// deadline, what it knows of the health of its parts, what the arm is sent, how the cycle is
// counted and how the loop winds down. Apart from the loop so that each rule can be read and
// tested without a clock, an input or an arm.

#include <chrono>
#include <cstdint>
#include <string>

#include "mdesc/live/arm.hpp"
#include "mdesc/live/input.hpp"
#include "mdesc/live/loop.hpp"

namespace mdesc::live::detail {

/// When a cycle runs, against its deadline.
struct Wake {
  std::uint64_t index = 0;    ///< the deadline the cycle runs as, after skipping
  std::uint64_t skipped = 0;  ///< deadlines passed over: the wake-up came a period or more late
  double lateness = 0;        ///< s after the deadline it was due at; 0 when it woke early
  double t = 0;               ///< s since the start: `index` / rate
  Clock::time_point now;      ///< the wake-up
};

/// The cycle due at deadline `index` (start + index * period) woke at `now`. Deadlines that
/// passed by a period or more are skipped rather than run in a burst, since the driver would
/// queue the extra commands and keep the arm moving. A signal may wake the loop before its
/// deadline: that cycle simply runs early.
Wake wake_at(Clock::time_point start, std::chrono::nanoseconds period, double rate_hz,
             std::uint64_t index, Clock::time_point now);

/// The operator's command this cycle: the latched one, or zero before the first.
Twist requested_twist(const InputPoll& poll);

/// What the cycle knows of its parts at `now`, for assess_faults: a non-finite `requested`
/// counts as invalid input.
CycleHealth cycle_health(const InputPoll& poll, const ArmState& arm, const Twist& requested,
                         Clock::time_point now, double lateness, bool stopping);

/// The arm's pose can be used: it has reported one and it is finite.
bool pose_known(const CycleHealth& health);

/// What the arm is sent.
struct SafeCommand {
  Twist twist;
  bool clamped = false;  ///< the request exceeded a limit and was scaled down
};
/// Zero under any fault, else the request; then clamped to the safety limits.
SafeCommand safe_command(const Twist& requested, FaultSet faults, const SafetyOptions& safety);

/// The operator's grasp and release go to the gripper only when the arm is linked and the
/// loop is not stopping.
bool gripper_usable(ArmLink link, FaultSet faults);

/// Counts one cycle in the report: cycles, zeroed and clamped cycles, cycles per fault.
void count_cycle(LoopReport& report, FaultSet faults, bool clamped);

/// How the loop ends: the first reason to stop is the one reported, then `stop_cycles` more
/// cycles (which command zero: stopping is a fault) are run before the end.
class StopSequence {
 public:
  explicit StopSequence(int stop_cycles) : stop_cycles_(stop_cycles) {}
  /// Starts stopping for `reason`, unless stopping already; `detail` goes to the report when
  /// it has none yet.
  void begin(StopReason reason, std::string detail, LoopReport& report);
  bool stopping() const { return left_ >= 0; }
  /// At the end of a cycle: true when that was the last one.
  bool end_cycle();

 private:
  int stop_cycles_;
  int left_ = -1;  // -1 while running; then the zero cycles still to send
};

}  // namespace mdesc::live::detail
