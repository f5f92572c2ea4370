#pragma once
// The fixed-rate loop of live mode. Each cycle, on absolute deadlines of the monotonic clock:
// poll the input (latest command, latched), read the arm's pose, apply the safety rules and
// clamps, command the arm, run the intention engine, hand the cycle to the sinks (recorder,
// printer), and time it. Statistics come back as data when the loop ends.
//
// Example:
//   live::SimArmOptions sim;
//   auto arm = live::make_sim_arm(sim);
//   live::TraceRecorder rec(file, {.period = 0.01});
//   std::atomic<int> stop{0};
//   live::CycleSink* sinks[] = {&rec};
//   live::LoopReport r = live::run_loop(*input, *arm, engine, sinks, {}, stop);

#include <array>
#include <atomic>
#include <cstdint>
#include <nlohmann/json_fwd.hpp>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "mdesc/live/arm.hpp"
#include "mdesc/live/input.hpp"
#include "mdesc/live/stats.hpp"
#include "mdesc/live/types.hpp"

namespace mdesc::live {

/// Why a cycle commanded zero velocity (several may hold at once).
enum class Fault : std::uint8_t {
  kStopRequested,  ///< a signal or the caller asked the loop to stop
  kInputSilent,    ///< no proof of life from the input for longer than input_timeout
  kInputLost,      ///< the input went away (or ended)
  kInputInvalid,   ///< non-finite or malformed input in this cycle
  kArmWaiting,     ///< no pose from the arm yet
  kArmLost,        ///< the arm, its driver or the master went away, or its pose is stale
  kOverrun,        ///< the cycle woke up later than max_lateness after its deadline
};
inline constexpr std::size_t kFaultCount = 7;

/// "stop-requested", "input-silent", ... (stable; used in machine output).
std::string_view to_string(Fault f);

/// A set of faults, one bit each.
class FaultSet {
 public:
  void set(Fault f) { bits_ |= static_cast<std::uint8_t>(1u << static_cast<unsigned>(f)); }
  bool has(Fault f) const { return (bits_ >> static_cast<unsigned>(f)) & 1u; }
  bool any() const { return bits_ != 0; }
  std::uint8_t bits() const { return bits_; }
  friend bool operator==(FaultSet, FaultSet) = default;

 private:
  std::uint8_t bits_ = 0;
};

/// The safety rules (docs/live.md, "Safety"). Any fault zeroes the velocity of that cycle.
struct SafetyOptions {
  double max_linear = 0.20;    ///< m/s; a faster command is scaled down along its direction
  double max_angular = 0.60;   ///< rad/s; likewise
  double input_timeout = 0.5;  ///< s without proof of life from the input; 0 disables
  double arm_timeout = 0.5;    ///< s without a fresh pose from the arm; 0 disables
  double max_lateness = 0.03;  ///< s a cycle may wake after its deadline before it is zeroed
};

/// What one cycle knows of its parts, for assess_faults.
struct CycleHealth {
  InputState input = InputState::kActive;
  double input_silence = 0;    ///< s since the input's last proof of life
  bool input_invalid = false;  ///< malformed input this cycle, or a non-finite command
  ArmLink arm = ArmLink::kOk;
  bool pose_finite = true;  ///< the arm's pose is finite
  double pose_age = 0;      ///< s since the arm's pose was received
  double lateness = 0;      ///< s the cycle woke after its deadline
  bool stopping = false;    ///< a stop was asked for, or the loop is stopping
};

/// The faults of a cycle under the safety rules: an input that is not active (lost or ended)
/// or, active, silent longer than input_timeout; invalid input; an arm without a pose yet, or
/// lost, with a non-finite pose or one older than arm_timeout; a wake-up later than
/// max_lateness; a stop. A timeout of 0 never fires.
FaultSet assess_faults(const CycleHealth& health, const SafetyOptions& safety);

struct LoopOptions {
  double rate_hz = 100.0;  ///< cycles per second (kinova-ros requires 100)
  double duration = 0.0;   ///< s; 0 runs until stopped or until the input ends
  SafetyOptions safety;
  bool stop_when_input_ends = true;  ///< replay/stdin at their end finish the loop
  /// A lost input (InputState::kLost is final) finishes the loop with kInputLost; false keeps
  /// commanding zero until stopped.
  bool stop_when_input_lost = false;
  int stop_cycles = 3;    ///< zero-velocity cycles sent after a stop, before the end
  bool realtime = false;  ///< try SCHED_FIFO and mlockall (needs privileges)
};

/// One cycle, as handed to the sinks.
struct CycleRecord {
  std::uint64_t index = 0;  ///< deadline number since the start (skipped deadlines count)
  CycleInput input;         ///< the sample (t, pose, commanded velocity, events)
  bool pose_valid = false;  ///< false while the arm has not reported a pose: nothing to record
  Twist requested;          ///< the operator's command before safety and clamps
  Intention intention;      ///< the engine's answer (empty when the pose is not valid)
  FaultSet faults;
  bool clamped = false;                  ///< the command exceeded a limit and was scaled down
  double lateness = 0;                   ///< s the cycle woke after its deadline
  std::span<const std::string> notices;  ///< new input problems ("stdin:3: ...")
};

/// Receives every cycle on the loop's thread; must be quick (it counts as cycle work).
class CycleSink {
 public:
  virtual ~CycleSink() = default;
  /// Returns false to stop the loop (e.g. the recording file failed); the loop then stops the
  /// arm and reports kSinkFailed with the sink's error().
  virtual bool on_cycle(const CycleRecord& cycle) = 0;
  virtual std::string error() const { return {}; }
};

enum class StopReason : std::uint8_t {
  kDuration,    ///< LoopOptions::duration elapsed
  kInputEnded,  ///< the input ended (stop_when_input_ends)
  kInputLost,   ///< the input was lost (stop_when_input_lost): a read error, a dead daemon
  kStopFlag,    ///< the stop flag was raised (a signal: LoopReport::signal)
  kSinkFailed,  ///< a sink returned false
  kException,   ///< the engine, the input or the arm threw; the arm was stopped first
};
std::string_view to_string(StopReason r);

struct LoopReport {
  StopReason reason = StopReason::kDuration;
  int signal = 0;            ///< value of the stop flag when it stopped the loop (signal number)
  std::string detail;        ///< sink error, exception text, input end detail
  std::uint64_t cycles = 0;  ///< cycles run (stop cycles included)
  std::uint64_t missed_deadlines = 0;  ///< deadlines skipped because a cycle ran too late
  std::uint64_t overruns = 0;          ///< cycles whose work took longer than a period
  std::uint64_t zeroed_cycles = 0;     ///< cycles that commanded zero because of a fault
  std::uint64_t clamped_cycles = 0;
  std::array<std::uint64_t, kFaultCount> fault_cycles{};  ///< per Fault
  TimingStats work;               ///< wake-up to end of the cycle's work (s)
  TimingStats jitter;             ///< wake-up lateness after the deadline (s)
  double elapsed = 0;             ///< s from the first deadline to the end
  bool realtime_granted = false;  ///< SCHED_FIFO was obtained
};

/// Runs the loop until the duration elapses, the input ends, a sink fails or `stop` becomes
/// non-zero (a signal handler sets it: see SignalStop). The arm is commanded zero before this
/// returns, whatever the reason; exceptions from the parts are caught and reported.
LoopReport run_loop(Input& input, Arm& arm, IntentionEngine& engine,
                    std::span<CycleSink* const> sinks, const LoopOptions& options,
                    const std::atomic<int>& stop);

/// The report as JSON (stable keys; seconds): {"reason", "signal", "detail", "cycles",
/// "missed_deadlines", "overruns", "zeroed_cycles", "clamped_cycles", "faults": {name: cycles},
/// "work": {"count","p50","p99","max","mean"}, "jitter": {...}, "elapsed", "realtime"}.
nlohmann::json to_json(const LoopReport& report);

/// The names of `faults` in Fault order, joined by `sep`: "input-silent,arm-lost".
std::string fault_names(FaultSet faults, std::string_view sep);

/// The report as `mdesc live` ends with it on stderr, lines starting "mdesc live: ": cycles at
/// `rate_hz`, elapsed time and why it stopped, missed deadlines, overruns, zeroed and clamped
/// cycles; work and jitter percentiles (us); the cycles per fault, when any.
std::string report_text(const LoopReport& report, double rate_hz);

/// Scales `v` down so that |v_B| <= max_linear and |w_B| <= max_angular (direction kept).
/// Returns true when it changed anything.
bool clamp_twist(Twist& v, double max_linear, double max_angular);

}  // namespace mdesc::live
