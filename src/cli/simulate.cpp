// mdesc simulate: a seeded synthetic SpaceMouse operator writing a labelled NDJSON trace
// (eval/simulate.hpp simulates, eval/simulate_spec.hpp reads the spec and writes the trace).

#include "mdesc/eval/simulate.hpp"

#include <fmt/format.h>

#include "commands.hpp"
#include "mdesc/eval/simulate_spec.hpp"
#include "output_file.hpp"
#include "session.hpp"
#include "subcommand.hpp"

namespace mdesc::cli {
namespace {

struct SimulateOptions {
  SessionPaths paths;
  std::vector<std::string> actions;  ///< "pick sponge1 table1 jaco", in order
  std::vector<std::string> styles;   ///< the k-th applies to the k-th action; missing: auto
  std::uint64_t seed = 1;
  std::uint64_t max_samples = eval::SimulationSpec::kDefaultMaxSamples;
  eval::OperatorModel op;
  std::string output;  ///< empty or "-": standard output
  ColorMode color = ColorMode::kAuto;
};

int run_simulate(const SimulateOptions& o, Io& io) {
  if (o.styles.size() > o.actions.size())
    return input_error(
        io, fmt::format("{} --style given for {} --action", o.styles.size(), o.actions.size()));
  if (o.op.reaim_max < o.op.reaim_min)
    return input_error(io, "--reaim-max is less than --reaim-min");
  auto session = load_session(o.paths, io, o.color);
  if (!session) return kExitInput;
  eval::SimulationSpec spec;
  spec.seed = o.seed;
  spec.max_samples = o.max_samples;
  spec.op = o.op;
  spec.world_name = eval::header_world_name(o.paths.world, o.output);
  if (auto added = eval::add_actions(spec, *session->task, o.actions, o.styles); !added)
    return input_error(io, added.error());
  const auto sim = eval::simulate(*session->task, *session->model, *session->world, spec);
  if (!sim) return input_error(io, sim.error());
  const std::string text = eval::trace_text(*sim);
  if (o.output.empty() || o.output == "-") {
    io.out << text;
    io.out.flush();
    return io.out ? kExitOk : kExitInput;
  }
  return write_file(io, o.output, text) ? kExitOk : kExitInput;
}

}  // namespace

void setup_simulate(CLI::App& app, RunState& state) {
  auto [o, sub] = add_task_subcommand<SimulateOptions>(app, "simulate", WorldFrom::kArgument);
  sub->add_option("--action", o->actions, "A grounded action to perform, in order (repeatable)")
      ->required()
      ->type_name("ACTION")
      ->expected(1)
      ->allow_extra_args(false)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  sub->add_option("--style", o->styles,
                  "Approach of the k-th --action's grasp: auto, above or side (repeatable)")
      ->check(CLI::IsMember({"auto", "above", "side"}))
      ->expected(1)
      ->allow_extra_args(false)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  sub->add_option("--seed", o->seed, "Seed of the operator's randomness")->default_val(1);
  sub->add_option("-o,--output", o->output, "Write the trace here (atomically) instead of stdout")
      ->type_name("NDJSON");
  sub->add_option("--max-samples", o->max_samples,
                  "Stop with an error when the trace would pass this many samples (a motion that "
                  "never ends)")
      ->check(CLI::Range(std::uint64_t{1}, std::uint64_t{100'000'000}))
      ->default_val(o->max_samples);
  auto* op = &o->op;
  const char* g = "Operator model";
  const CLI::Validator positive = finite_positive();
  const CLI::Validator nonneg = finite_nonnegative();
  // Each option of the operator model: its check, its default shown, its group.
  auto add = [sub](const std::string& name, auto& value, const std::string& help,
                   const CLI::Validator& check, const char* group) {
    sub->add_option(name, value, help)->check(check)->default_val(value)->group(group);
  };
  add("--rate", op->rate, "Samples per second (Hz)", finite_range(1.0, 10000.0), g);
  add("--max-speed", op->max_speed, "Peak speed of a sub-movement (m/s)", positive, g);
  add("--noise", op->noise,
      "Scales heading noise, pause rate, hesitation and cross-talk (0 = steady)", nonneg, g);
  add("--heading-noise", op->heading_noise, "Aiming error at each re-aim, std dev (rad)", nonneg,
      g);
  add("--reaim-min", op->reaim_min, "Shortest interval between re-aims (s)", positive, g);
  add("--reaim-max", op->reaim_max, "Longest interval between re-aims (s)", positive, g);
  add("--pause-rate", op->pause_rate, "Pauses per second of movement", nonneg, g);
  add("--pause-max", op->pause_max, "Longest pause (s); pauses last 0.2 s or more", nonneg, g);
  add("--hesitation", op->hesitation, "Probability that a grasp first heads for a similar object",
      finite_range(0.0, 1.0), g);
  add("--dead-zone", op->dead_zone, "Device dead zone per axis (fraction of full scale)",
      finite_range(0.0, 0.99), g);
  add("--levels", op->levels, "Device counts per direction (quantisation)", CLI::Range(1, 100000),
      g);
  add("--crosstalk", op->crosstalk, "Per-axis device noise, std dev (fraction of full scale)",
      nonneg, g);
  add("--linear-scale", op->full_scale,
      "Linear speed at full deflection (m/s; live's option of the same name)", positive, g);
  add("--angular-scale", op->full_scale_angular,
      "Angular speed at full deflection (rad/s; live's option of the same name)", positive, g);
  const char* r = "Realistic operator (off by default; see man mdesc-simulate)";
  add("--rest-fraction", op->rest_fraction,
      "Fraction of samples after the first input with the hand off the device (0 = off)",
      finite_range(0.0, 0.99), r);
  add("--burst", op->burst_median, "Median duration of a burst of command between rests (s)",
      finite_range(0.001, 60.0), r);
  sub->add_flag("--saturate", op->saturate,
                "Joystick-like: every axis at -full, 0 or +full (directions quantised to axes and "
                "diagonals)")
      ->group(r);
  add("--hesitate-switches", op->hesitate_switches,
      "A hesitating grasp switches back and forth to the closest similar object N more times",
      CLI::Range(0, 20), r);
  add("--autonomy", op->autonomy,
      "Shared control: weight of the assistance in the arm's velocity (0 = off, 1 = "
      "the arm's own)",
      finite_range(0.0, 1.0), r);
  add("--assist-error", op->assist_error,
      "Probability that the assistance heads for a wrong goal in a movement (with --autonomy)",
      finite_range(0.0, 1.0), r);
  add("--correction-rate", op->correction_rate,
      "Corrections per second of the operator under shared control (with --autonomy)",
      finite_range(0.001, 100.0), r);
  sub->add_flag("--events", op->events,
                "A grasp or release event instead of the commit of an action that binds or frees "
                "an object")
      ->group(r);
  add_world_options(sub, o->paths, o->color);
  finish_subcommand(sub, state, [o](Io& io) { return run_simulate(*o, io); });
}

}  // namespace mdesc::cli
