// mdesc live: the recognition engine of `score` on the fixed-rate loop of the live module,
// between an operator input (spacenav, ros, ndjson:-, replay:FILE) and an arm (sim, ros, none).
// The run is put together by live/session.hpp, its output formatted by live/cycle_text.hpp.

#include <fmt/format.h>
#include <unistd.h>

#include <filesystem>

#include "commands.hpp"
#include "mdesc/live/cycle_text.hpp"
#include "mdesc/live/frames.hpp"
#include "mdesc/live/session.hpp"
#include "mdesc/live/signal.hpp"
#include "mdesc/recognize/replay.hpp"
#include "safe_text.hpp"
#include "session.hpp"
#include "subcommand.hpp"

namespace mdesc::cli {
namespace {

using live::CycleFormat;

struct LiveOptions {
  SessionPaths paths;
  RecognizerCli recognizer;
  live::SessionConfig live;  ///< --input, --arm, --record..., the loop's, inputs' and arms' options
  CycleFormat format = CycleFormat::kText;
  ColorMode color = ColorMode::kAuto;
  bool stdin_is_tty = false;  ///< set by setup_live; a hint is printed for ndjson:- on a TTY
};

int run_live(const LiveOptions& o, Io& io) {
  live::SessionConfig config = o.live;
  config.read_paths = {o.paths.domain, o.paths.world, o.paths.geometry};
  config.world_name = std::filesystem::path(o.paths.world).filename().string();
  auto prepared = live::Session::prepare(std::move(config));
  if (!prepared) return input_error(io, prepared.error());
  live::Session& live_session = **prepared;
  auto session = load_session(o.paths, io, o.color);
  if (!session) return kExitInput;
  if (session->world->manipulator)
    live_session.config().arms.sim.start = live::base_pose(*session->world->manipulator);
  RecognizerCli rec = o.recognizer;
  if (!resolve_recognizer(rec, io)) return kExitInput;
  recognize::Engine engine(*session->task, *session->model, rec.engine);
  if (auto e = live_session.check_replay(*session, rec.engine)) {
    const bool color = use_color(o.color, io.err_is_tty, io);
    io.err_raw(color) << recognize::render_replay_error(*e, color);
    return kExitInput;
  }

  // Before the parts: a ^C during a slow ROS connect still ends cleanly.
  live::SignalStop signals;
  if (auto ok = live_session.open(); !ok) return input_error(io, ok.error());
  io.err << live_session.input_hint(o.stdin_is_tty);

  live::RecognizerEngine adapter(engine, 1.0 / o.live.loop.rate_hz);
  // The status line of a terminal is mdesc's own control (\r, erase, bold): unfiltered, with
  // the names in it escaped.
  live::CycleText text(o.format, adapter,
                       {io.out_is_tty, use_color(o.color, io.out_is_tty, io),
                        [](std::string_view s) { return escape_unsafe(s); }});
  live::CyclePrinter printer(text, io.out, io.err, &io.out_raw());
  io.err << live_session.describe(adapter);
  io.err.flush();
  const live::LoopReport report = live_session.run(adapter, printer, signals.flag());
  printer.finish();
  const live::RunEnd end = live_session.finish(report, printer.broken_pipe());
  io.err << end.message;
  return end.status;
}

/// The options of the Safety group: clamps, timeouts, lateness.
void add_safety_options(CLI::App* sub, LiveOptions& o) {
  auto add = [sub](const std::string& name, double& value, const std::string& what) {
    sub->add_option(name, value, what)
        ->check(finite_nonnegative())
        ->default_val(value)
        ->group("Safety");
  };
  auto& safety = o.live.loop.safety;
  add("--max-linear", safety.max_linear, "Clamp on the commanded linear speed (m/s)");
  add("--max-angular", safety.max_angular, "Clamp on the commanded angular speed (rad/s)");
  add("--input-timeout", safety.input_timeout,
      "Zero velocity after this long without word from the input (s, 0 = never)");
  add("--arm-timeout", safety.arm_timeout,
      "Zero velocity after this long without a fresh arm pose (s, 0 = never)");
  add("--max-lateness", safety.max_lateness,
      "Zero velocity in a cycle that wakes this late after its deadline (s)");
  add("--connect-timeout", o.live.arms.ros.connect_timeout,
      "ros arm: time to wait for the ROS master and the driver (s)");
}

/// The options of the Input shaping group (spacenav, ros and keyboard inputs).
void add_shaping_options(CLI::App* sub, const std::shared_ptr<LiveOptions>& o) {
  const char* shaping = "Input shaping";
  const CLI::Validator nonneg = finite_nonnegative();
  auto add_shaping = [&](const std::string& name, double live::CommandShaping::*field,
                         const std::string& what, CLI::Validator check) {
    sub->add_option_function<double>(
           name,
           [o, field](double v) {
             o->live.inputs.spacenav.shaping.*field = v;
             o->live.inputs.ros.shaping.*field = v;
             if (field == &live::CommandShaping::linear_scale)
               o->live.inputs.keyboard.linear_speed = v;
             if (field == &live::CommandShaping::angular_scale)
               o->live.inputs.keyboard.angular_speed = v;
           },
           what)
        ->check(check)
        ->default_val(o->live.inputs.spacenav.shaping.*field)
        ->group(shaping);
  };
  add_shaping("--dead-zone", &live::CommandShaping::dead_zone,
              "Fraction of full deflection ignored around zero (spacenav, ros)",
              finite_range(0.0, 0.95));
  add_shaping("--linear-scale", &live::CommandShaping::linear_scale,
              "Linear speed at full deflection, or of a held key (m/s; spacenav, ros, keyboard)",
              nonneg);
  add_shaping("--angular-scale", &live::CommandShaping::angular_scale,
              "Angular speed at full deflection, or of a held key (rad/s; spacenav, ros, keyboard)",
              nonneg);
  sub->add_option(
         "--axis-map", o->live.axis_map,
         "spacenav: device axis behind vx,vy,vz,wx,wy,wz, each of x y z rx ry rz, '-' negates")
      ->default_str(o->live.axis_map)
      ->group(shaping)
      ->type_name("MAP");
  sub->add_option("--device-full-scale", o->live.inputs.spacenav.full_scale,
                  "spacenav: device units at full deflection (350 to 512 by model)")
      ->check(finite_positive())
      ->default_val(o->live.inputs.spacenav.full_scale)
      ->group(shaping);
  sub->add_option("--twist-topic", o->live.inputs.ros.topic,
                  "ros input: the geometry_msgs/Twist topic")
      ->default_str(o->live.inputs.ros.topic)
      ->group(shaping)
      ->type_name("TOPIC");
}

}  // namespace

void setup_live(CLI::App& app, RunState& state) {
  auto [o, sub] = add_task_subcommand<LiveOptions>(app, "live", WorldFrom::kArgument);
  sub->add_option("--input", o->live.input,
                  "Operator input: spacenav, ros (/spacenav/twist), keyboard (the terminal; keys "
                  "below), ndjson:- (standard input) or replay:FILE (a recorded trace, in real "
                  "time)")
      ->default_str("ndjson:-")
      ->type_name("SPEC");
  sub->add_option("--arm", o->live.arm,
                  "Arm: sim (a simulated JACO-like arm), ros[:ROBOT] (kinova-ros, default robot "
                  "j2n6s300) or none")
      ->default_str("sim")
      ->type_name("SPEC");
  sub->add_option("--rate", o->live.loop.rate_hz, "Loop rate (Hz); kinova-ros needs 100")
      ->check(finite_range(1.0, 1000.0))
      ->default_val(100.0);
  sub->add_option("--duration", o->live.loop.duration,
                  "Stop after this many seconds (0 = until the input ends or ^C)")
      ->check(finite_nonnegative())
      ->default_val(0.0);
  sub->add_option("--record", o->live.record,
                  "Write every cycle to this trace (NDJSON; score and eval read it)")
      ->type_name("NDJSON");
  sub->add_option(
         "--record-bag", o->live.record_bag,
         "Also write every cycle to this ROS 1 bag: command, arm velocity, pose, intention "
         "(builds with ROS)")
      ->type_name("BAG");
  add_choice<CycleFormat>(sub, "--format", o->format,
                          {{"text", CycleFormat::kText}, {"ndjson", CycleFormat::kNdjson}},
                          "Output: text (a live line on a TTY) or ndjson (one line per cycle)");
  sub->add_flag(
      "--realtime", o->live.loop.realtime,
      "Run the loop with SCHED_FIFO and locked memory (needs CAP_SYS_NICE or an rtprio limit)");
  add_recognizer_options(sub, o->recognizer);

  add_safety_options(sub, *o);
  add_shaping_options(sub, o);
  add_world_options(sub, o->paths, o->color);
  finish_subcommand(sub, state, [o](Io& io) {
    o->stdin_is_tty = ::isatty(0) == 1;
    return run_live(*o, io);
  });
}

}  // namespace mdesc::cli
