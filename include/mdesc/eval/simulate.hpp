#pragma once
// A seeded synthetic operator (issue 5): produces labelled traces for a world and a sequence of
// grounded actions, for `mdesc simulate` and the bundled study. It models how people steer a
// SpaceMouse, not the descriptor costs: it plans waypoints from each action's targets, aims
// with a heading error it corrects a few times a second, moves in bell-shaped sub-movements,
// pauses, sometimes starts toward a similar distractor first, and its commands pass through
// the device's dead zone and quantisation. The simulated arm integrates the command,
// p_WE(t + dt) = p_WE(t) + v dt. Same inputs and seed: the same records, bit for bit.
//
// Held-out joystick trials (issue 12, item 6) showed what that operator lacks; each of these
// is an option, off by default so that the default traces stay as they were: a resting hand
// (short bursts of command, long rests of exactly zero), joystick-like saturated commands,
// switching back and forth between the target and the closest distractor, shared control
// (the arm moves by itself, the operator only corrects now and then), and grasp / release
// events in place of commits.
//
// Example:
// ```
// eval::SimulationSpec spec;
// spec.actions.push_back({*engine.parse_action("pick cup1 table1 jaco"),
//                         eval::ApproachStyle::kAbove});
// spec.seed = 7;
// diag::Expected<eval::Simulation> sim = eval::simulate(task, model, world, spec);
// if (!sim) fail(sim.error());
// for (const auto& r : sim->records) writer.write(r);
// ```

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "mdesc/diag/expected.hpp"
#include "mdesc/ground/grounder.hpp"
#include "mdesc/ground/task.hpp"
#include "mdesc/recognize/engine.hpp"
#include "mdesc/trace/record.hpp"
#include "mdesc/world/world.hpp"

namespace mdesc::eval {

/// How the hand approaches a line target (an object's axis) before grasping it.
enum class ApproachStyle : std::uint8_t {
  kAuto,   ///< standing object (axis within 45 deg of vertical): side; flat object: above
  kAbove,  ///< from above, down onto the closest point (e.g. a mug grasped by its rim)
  kSide,   ///< horizontally at the grasp point's height
};

/// "auto", "above", "side".
std::optional<ApproachStyle> parse_approach_style(std::string_view s);

/// The operator and device model. Defaults are the documented ones (man mdesc-simulate).
struct OperatorModel {
  double rate = 100;                ///< samples per second (Hz)
  double max_speed = 0.10;          ///< peak speed of a sub-movement (m/s), varied +-20 %
  double heading_noise = 0.25;      ///< std dev of the aiming error at each re-aim (rad)
  double reaim_min = 0.2;           ///< the operator re-aims after a uniform interval (s) ...
  double reaim_max = 0.5;           ///< ... between these
  double pause_rate = 0.15;         ///< pauses per second of movement (Poisson)
  double pause_max = 0.8;           ///< pause length, uniform in [0.2, pause_max] (s)
  double hesitation = 0.3;          ///< probability that a grasp starts toward a distractor
  double dead_zone = 0.08;          ///< per axis, fraction of full scale reading as 0
  int levels = 350;                 ///< device counts per direction (quantisation)
  double crosstalk = 0.03;          ///< per-axis noise, std dev as a fraction of full scale
  double full_scale = 0.2;          ///< linear speed at full deflection (m/s)
  double full_scale_angular = 1.0;  ///< angular speed at full deflection (rad/s)
  /// Multiplies heading_noise, pause_rate, hesitation and crosstalk (0: a steady operator).
  double noise = 1.0;

  // ---- the realistic behaviours (issue 12, item 6); the defaults turn them off

  /// Target fraction of the samples after the first input whose command is exactly zero, in
  /// [0, 0.99). Above 0 the operator moves in bursts and takes the hand off the device
  /// between them (holds and pauses read exactly 0 too); each rest is sized from the
  /// fraction so far (see burst_median).
  double rest_fraction = 0;
  /// Median duration of a burst of command (s) when rest_fraction > 0, and of a correction
  /// when autonomy > 0: log-normal, log std 0.5, cut to [burst_median / 4, 4 burst_median].
  double burst_median = 0.4;
  /// Joystick-like commands: every axis reads -full, 0 or +full (the stick at its stop or
  /// centred), so the direction is quantised to the axes and their diagonals and the speed
  /// per axis is full_scale (full_scale_angular when tilting).
  bool saturate = false;
  /// A hesitating grasp (see hesitation) turns from the distractor back toward the true
  /// target and again to the distractor this many more times; above 0 the distractor is the
  /// similar object closest to the target. 0: one detour toward a random similar object.
  int hesitate_switches = 0;
  /// Shared control, in [0, 1]: the arm's velocity blends the operator's command with the
  /// assistance's, v = (1 - autonomy) v_command + autonomy v_assist, where the assistance
  /// heads for the goal it believes in. The operator's command is zero but for corrections.
  double autonomy = 0;
  /// With autonomy > 0: probability that the assistance believes in a wrong goal for a
  /// movement (the target displaced horizontally by 5 to 15 cm, as by a neighbouring object).
  double assist_error = 0.5;
  /// With autonomy > 0: corrections per second (Poisson), each a burst toward the true target
  /// that halves the assistance's error.
  double correction_rate = 0.5;
  /// Write a grasp or release event instead of the commit of an action whose effect binds an
  /// object to the manipulator or frees it (see binding_event), after a few samples of a still
  /// hand; other actions are then not committed at all (the trace holds what a gripper tells).
  bool events = false;
};

/// Whether the operator model's parameters are in range (finite, within their bounds); MD0900
/// (BadOptionValue) naming the first one that is not.
diag::Status validate(const OperatorModel& op);

struct SimulatedAction {
  ground::GroundAction action;
  ApproachStyle style = ApproachStyle::kAuto;
};

struct SimulationSpec {
  std::vector<SimulatedAction> actions;
  std::uint64_t seed = 1;
  OperatorModel op;
  std::string world_name;  ///< for the trace header ("kitchen.world.json"); empty: none
  /// The budget of samples of the whole trace. Options can ask for motion that never ends (a
  /// speed of 1e-300 m/s, pauses of 1e300 s): past the budget the simulation stops with an
  /// error naming the action, instead of filling memory.
  std::uint64_t max_samples = kDefaultMaxSamples;
  static constexpr std::uint64_t kDefaultMaxSamples = 1'000'000;
};

struct Simulation {
  trace::TraceHeader header;
  /// Samples with labels, then a `commit` record (or with OperatorModel::events, a grasp or
  /// release event) after each action, and an `objects` record where a placed object moved,
  /// in time order.
  std::vector<trace::TraceRecord> records;
};

/// The event an action's effect means to the hand: kGrasp when it adds an atom whose
/// arguments hold `manipulator` and another object (pick: `(bound ?o ?m)`), kRelease when it
/// deletes one (place); none when it does neither, or both.
std::optional<trace::EventKind> binding_event(const ground::StateChange& change,
                                              ground::ObjectId manipulator);

/// Plays the actions in order from the world's initial state and manipulator pose. Each
/// action must be applicable when its turn comes (its precondition is checked). A spec that
/// cannot be simulated fails, naming the action and why: MD0900 (BadOptionValue) for an
/// invalid operator model, no actions, an action not applicable or a motion past
/// SimulationSpec::max_samples; MD0800 (UnsupportedConstruct) for an action whose :motion gives
/// the operator nothing to steer toward.
diag::Expected<Simulation> simulate(const ground::Task& task, const recognize::MotionModel& model,
                                    const world::World& world, const SimulationSpec& spec);

}  // namespace mdesc::eval
