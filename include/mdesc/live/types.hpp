#pragma once
// Live mode (docs/live.md): the values that flow through one cycle of the fixed-rate loop, and
// the interface of the engine that turns them into an intention. Frames: B is the robot
// base frame (the world frame of the trace), E the end effector, O the operator's frame.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <chrono>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "mdesc/trace/record.hpp"

namespace mdesc::live {

/// The loop's clock: CLOCK_MONOTONIC on Linux, never adjusted by NTP steps.
using Clock = std::chrono::steady_clock;

/// A Cartesian end-effector velocity in the base frame B: v_B in m/s, w_B in rad/s.
struct Twist {
  Eigen::Vector3d v_B = Eigen::Vector3d::Zero();
  Eigen::Vector3d w_B = Eigen::Vector3d::Zero();

  static Twist zero() { return {}; }
  bool is_zero() const { return v_B.isZero(0.0) && w_B.isZero(0.0); }
  bool all_finite() const { return v_B.allFinite() && w_B.allFinite(); }
};

/// The end-effector pose in the base frame: position p_BE (m) and orientation q_BE.
struct Pose {
  Eigen::Vector3d p_BE = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q_BE = Eigen::Quaterniond::Identity();
};

/// A discrete operator event, written into the trace as {"t": .., "event": "grasp"}.
enum class OperatorEvent : std::uint8_t { kGrasp, kRelease };

/// "grasp" / "release", the spelling of the trace format.
std::string_view to_string(OperatorEvent e);
/// Parses "grasp" / "release"; nullopt for anything else.
std::optional<OperatorEvent> parse_operator_event(std::string_view s);

/// What the intention engine sees in one cycle. It is exactly the trace sample that the
/// recorder writes for this cycle, so that `score` on the recording sees the same data.
struct CycleInput {
  double t = 0;    ///< s since the loop started (the cycle's nominal deadline)
  Pose pose;       ///< end-effector pose read at the start of the cycle
  Twist velocity;  ///< velocity commanded to the arm in this cycle (after clamps and safety)
  std::span<const OperatorEvent> events;  ///< operator events of this cycle, in arrival order
  bool safety_stop = false;               ///< the velocity was forced to zero by a safety rule
  /// Object attributes that changed this cycle (a replayed trace's `objects` lines): applied
  /// before the sample, as the trace replay does.
  std::span<const trace::ObjectUpdate> objects;
  /// Grounded actions committed explicitly this cycle (a replayed trace's `commit` lines):
  /// applied after the events.
  std::span<const std::string> commits;
};

/// The engine's answer for one cycle.
struct Intention {
  std::optional<std::string>
      action;    ///< grounded action, "pick sponge1 table1 jaco"; none if unset
  double p = 0;  ///< probability of `action` in [0, 1]
  std::optional<std::string> commit;  ///< set in the cycle the engine commits to an action
};

/// The recognizer run by the loop, once per cycle, on the loop's thread. step() must not block:
/// its run time is part of the cycle's work time. Grasp and release reach it as
/// CycleInput::events; a commit it decides is returned in Intention::commit and recorded.
///
/// Example (an engine that never recognizes anything):
///   struct Idle : IntentionEngine {
///     Intention step(const CycleInput&) override { return {}; }
///   };
class IntentionEngine {
 public:
  virtual ~IntentionEngine() = default;
  virtual Intention step(const CycleInput& in) = 0;
};

}  // namespace mdesc::live
