#pragma once
// A seeded synthetic operator (issue 5): produces labelled traces for a world and a sequence of
// grounded actions, for `mdesc simulate` and the bundled study. It models how people steer a
// SpaceMouse, not the descriptor costs: it plans waypoints from each action's targets, aims
// with a heading error it corrects a few times a second, moves in bell-shaped sub-movements,
// pauses, sometimes starts toward a similar distractor first, and its commands pass through
// the device's dead zone and quantisation. The simulated arm integrates the command,
// p_WE(t + dt) = p_WE(t) + v dt. Same inputs and seed: the same records, bit for bit.
//
// Example:
// ```
// eval::SimulationSpec spec;
// spec.actions.push_back({*engine.parse_action("pick cup1 table1 jaco").action,
//                         eval::ApproachStyle::kAbove});
// spec.seed = 7;
// eval::Simulation sim = eval::simulate(task, model, world, spec);
// if (!sim.error.empty()) fail(sim.error);
// for (const auto& r : sim.records) writer.write(r);
// ```

#include <cstdint>
#include <string>
#include <vector>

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
  double rate = 100;             ///< samples per second (Hz)
  double max_speed = 0.10;       ///< peak speed of a sub-movement (m/s), varied +-20 %
  double heading_noise = 0.25;   ///< std dev of the aiming error at each re-aim (rad)
  double reaim_min = 0.2;        ///< the operator re-aims after a uniform interval (s) ...
  double reaim_max = 0.5;        ///< ... between these
  double pause_rate = 0.15;      ///< pauses per second of movement (Poisson)
  double pause_max = 0.8;        ///< pause length, uniform in [0.2, pause_max] (s)
  double hesitation = 0.3;       ///< probability that a grasp starts toward a distractor
  double dead_zone = 0.08;       ///< per axis, fraction of full scale reading as 0
  int levels = 350;              ///< device counts per direction (quantisation)
  double crosstalk = 0.03;       ///< per-axis noise, std dev as a fraction of full scale
  double full_scale = 0.2;       ///< linear speed at full deflection (m/s)
  double full_scale_angular = 1.0;  ///< angular speed at full deflection (rad/s)
  /// Multiplies heading_noise, pause_rate, hesitation and crosstalk (0: a steady operator).
  double noise = 1.0;
};

struct SimulatedAction {
  ground::GroundAction action;
  ApproachStyle style = ApproachStyle::kAuto;
};

struct SimulationSpec {
  std::vector<SimulatedAction> actions;
  std::uint64_t seed = 1;
  OperatorModel op;
  std::string world_name;  ///< for the trace header ("kitchen.world.json"); empty: none
};

struct Simulation {
  trace::TraceHeader header;
  /// Samples with labels, then a `commit` record after each action (and an `objects` record
  /// where a placed object moved), in time order.
  std::vector<trace::TraceRecord> records;
  std::string error;  ///< non-empty: the spec cannot be simulated (which action and why)
};

/// Plays the actions in order from the world's initial state and manipulator pose. Each
/// action must be applicable when its turn comes (its precondition is checked).
Simulation simulate(const ground::Task& task, const recognize::MotionModel& model,
                    const world::World& world, const SimulationSpec& spec);

}  // namespace mdesc::eval
