#include "live.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <optional>
#include <vector>

#include "mdesc/live/bag.hpp"
#include "mdesc/live/cycle_json.hpp"
#include "mdesc/live/frames.hpp"
#include "mdesc/live/recognizer_engine.hpp"
#include "mdesc/live/record.hpp"
#include "mdesc/live/signal.hpp"
#include "mdesc/recognize/replay.hpp"
#include "safe_text.hpp"
#include "trace_runner.hpp"

namespace mdesc::cli {
namespace {

/// Prints every cycle (ndjson), or the intention as text: one line rewritten in place on a
/// TTY, else a line whenever the intention or the faults change. Input notices go to stderr.
class LivePrinter final : public live::CycleSink {
 public:
  LivePrinter(LiveFormat format, const live::RecognizerEngine& engine, Io& io, bool color)
      : format_(format),
        engine_(engine),
        io_(io),
        color_(color),
        tty_(io.out_is_tty),
        raw_(format == LiveFormat::kText && tty_) {}

  bool on_cycle(const live::CycleRecord& c) override {
    for (const auto& n : c.notices) io_.err << "mdesc: warning: " << n << '\n';
    if (c.pose_valid)
      for (const auto& n : engine_.errors()) io_.err << "mdesc: warning: " << n << '\n';
    buf_.clear();
    if (format_ == LiveFormat::kNdjson) {
      ndjson(c);
    } else {
      text(c);
    }
    if (buf_.size() == 0) return true;
    // The status line of a terminal is mdesc's own control (\r, erase, bold): unfiltered, with
    // the names in it escaped by text().
    io_.out_raw(raw_).write(buf_.data(), static_cast<std::streamsize>(buf_.size()));
    io_.out.flush();
    // A closed stdout (broken pipe) ends the run quietly (man/mdesc.1, CONVENTIONS).
    if (!io_.out) broken_ = true;
    return !broken_;
  }

  std::string error() const override { return {}; }
  bool broken_pipe() const { return broken_; }

  /// Ends the rewritten TTY line so that the statistics start on a line of their own.
  void finish() {
    if (format_ == LiveFormat::kText && tty_ && printed_) {
      io_.out << '\n';
      io_.out.flush();
    }
  }

 private:
  void ndjson(const live::CycleRecord& c) {
    live::format_cycle_json(c, engine_, buf_);
    buf_.push_back('\n');
  }

  void text(const live::CycleRecord& c) {
    auto it = std::back_inserter(buf_);
    const std::string name = escape_unsafe(c.intention.action.value_or("uncertain"));
    const std::string faults = live::fault_names(c.faults, ",");
    const auto& out = engine_.outcomes(c);
    for (std::size_t i = 0; i < c.input.events.size(); ++i) {
      const std::string what =
          i >= out.size() ? std::string("ignored (no arm pose yet)")
          : out[i].commit
              ? fmt::format("commit {} ({} feasible now)", escape_unsafe(*out[i].commit),
                            out[i].feasible_after)
              : std::string("unresolved (nothing recognized that it ends), nothing committed");
      fmt::format_to(it, "{}{:>8.3f}  {}: {}\n", tty_ && printed_ ? "\r\x1b[K" : "", c.input.t,
                     live::to_string(c.input.events[i]), what);
      printed_ = false;
    }
    if (c.pose_valid)
      for (const auto& [action, feasible] : engine_.commits()) {
        fmt::format_to(it, "{}{:>8.3f}  commit {} ({} feasible now)\n",
                       tty_ && printed_ ? "\r\x1b[K" : "", c.input.t, escape_unsafe(action),
                       feasible);
        printed_ = false;
      }
    if (tty_) {
      // At most ~20 redraws a second: a terminal cannot show more and each write costs.
      if (c.input.events.empty() && printed_ && c.input.t - last_draw_ < 0.05) return;
      last_draw_ = c.input.t;
      const bool paint = color_;
      fmt::format_to(it, "\r{:>8.3f}  {}{}{}  p {:.2f}  |v| {:.3f} m/s{}{}{}{}\x1b[K", c.input.t,
                     paint ? "\x1b[1m" : "", name, paint ? "\x1b[0m" : "", c.intention.p,
                     c.input.velocity.v_B.norm(), faults.empty() ? "" : "  ",
                     paint && !faults.empty() ? "\x1b[31m" : "", faults,
                     paint && !faults.empty() ? "\x1b[0m" : "");
      printed_ = true;
      return;
    }
    if (printed_ && name == last_name_ && faults == last_faults_) return;
    fmt::format_to(it, "{:>8.3f}  {}  p {:.2f}{}{}\n", c.input.t, name, c.intention.p,
                   faults.empty() ? "" : "  ", faults);
    last_name_ = name;
    last_faults_ = faults;
    printed_ = true;
  }

  LiveFormat format_;
  const live::RecognizerEngine& engine_;
  Io& io_;
  bool color_, tty_;
  bool raw_;  ///< text on a terminal: written unfiltered, names escaped here
  fmt::memory_buffer buf_;
  bool printed_ = false, broken_ = false;
  double last_draw_ = 0;
  std::string last_name_, last_faults_;
};

bool parse_specs(const LiveOptions& o, live::InputSpec& input, live::ArmSpec& arm,
                 live::InputOptions& inputs, Io& io) {
  std::string error;
  auto in = live::parse_input_spec(o.input, error);
  auto a = in ? live::parse_arm_spec(o.arm, error) : std::nullopt;
  auto axes = a ? live::parse_axis_map(o.axis_map, error) : std::nullopt;
  if (!in || !a || !axes) {
    io.err << "mdesc: error: " << error << '\n';
    return false;
  }
  input = *in;
  arm = *a;
  inputs.spacenav.axes = *axes;
  return true;
}

/// The arm, the input and the recordings of a run, closed in the reverse order.
struct LiveParts {
  struct FileCloser {
    void operator()(std::FILE* f) const { std::fclose(f); }
  };
  live::OpenedArm arm;
  live::OpenedInput input;
  std::unique_ptr<std::FILE, FileCloser> record;
  std::unique_ptr<live::BagRecorder> bag;
};

/// A replay is read through once before the arm moves, by the replay of `score`: a commit that
/// is not applicable, or an object the world lacks, is an input error naming its line.
bool replay_reads_through(const LiveOptions& o, const Session& session,
                          const live::InputSpec& input_spec, Io& io) {
  // (Only a regular file: anything else, or a file that cannot be opened, is left to
  // open_input, which names the input and never blocks on a FIFO.)
  std::error_code regular_ec;
  if (input_spec.kind != live::InputSpec::Kind::kReplay ||
      !std::filesystem::is_regular_file(input_spec.argument, regular_ec) ||
      !std::ifstream(input_spec.argument).good())
    return true;
  recognize::Engine dry(*session.task, *session.model, o.recognizer.engine);
  recognize::TraceListener quiet;
  recognize::ReplayOptions ro;
  ro.max_gap = o.recognizer.engine.max_gap;
  if (auto out = recognize::replay_trace(dry, input_spec.argument, ro, quiet); out.error) {
    const bool color = use_color(o.color, io.err_is_tty, io);
    io.err_raw(color) << render_replay_error(*out.error, color);
    return false;
  }
  return true;
}

/// The recordings can be written: the build has rosbag for --record-bag, and neither names a
/// file this run reads (a recording over it would destroy it before it is read) or the other.
bool recordings_allowed(const LiveOptions& o, const live::InputSpec& input_spec, Io& io) {
  if (!o.record_bag.empty() && !live::built_with_rosbag()) {
    io.err << "mdesc: error: --record-bag needs a build with ROS 1 (Debian: librosbag-storage-dev "
              "and the ROS packages of scripts/deps.sh test); this mdesc was built without it\n";
    return false;
  }
  const std::vector<std::string> read_paths{
      o.paths.domain, o.paths.world, o.paths.geometry,
      input_spec.kind == live::InputSpec::Kind::kReplay ? input_spec.argument : std::string()};
  for (const auto& [option, path] :
       {std::pair{"--record", o.record}, std::pair{"--record-bag", o.record_bag}}) {
    if (path.empty()) continue;
    if (const auto same = live::same_file_as(path, read_paths)) {
      io.err << fmt::format(
          "mdesc: error: {} '{}' is the input '{}'; recording over it would destroy it\n", option,
          path, *same);
      return false;
    }
  }
  if (!o.record.empty() && o.record == o.record_bag) {
    io.err << fmt::format("mdesc: error: --record and --record-bag name the same file '{}'\n",
                          o.record);
    return false;
  }
  return true;
}

/// The recordings are created (an existing one truncated) only once the arm and the input are
/// open: a typo in --input or a daemon that is not running leaves the last recording as it was
/// (docs/hardening.md). On failure the arm is stopped.
bool open_recordings(const LiveOptions& o, const live::ArmSpec& arm_spec, LiveParts& parts,
                     Io& io) {
  if (!o.record.empty()) {
    std::string error;
    parts.record.reset(live::open_recording(o.record, error));
    if (!parts.record) {
      parts.arm.arm->stop();
      io.err << fmt::format("mdesc: error: cannot write '{}': {}\n", o.record, error);
      return false;
    }
  }
  if (!o.record_bag.empty()) {
    std::string error;
    live::BagOptions bag_options;
    bag_options.robot = arm_spec.robot.empty() ? o.arms.ros.robot : arm_spec.robot;
    parts.bag = live::BagRecorder::open(o.record_bag, bag_options, error);
    if (!parts.bag) {
      parts.arm.arm->stop();
      io.err << fmt::format("mdesc: error: --record-bag: cannot write '{}': {}\n", o.record_bag,
                            error);
      return false;
    }
  }
  return true;
}

/// Opens the arm, the input, then the recordings; on failure, says why (the arm stopped).
bool open_parts(const LiveOptions& o, const live::ArmSpec& arm_spec,
                const live::InputSpec& input_spec, LiveParts& parts, Io& io) {
  parts.arm = live::open_arm(arm_spec, o.arms);
  if (!parts.arm.arm) {
    io.err << fmt::format("mdesc: error: cannot open arm '{}': {}\n", o.arm, parts.arm.error);
    return false;
  }
  parts.input = live::open_input(input_spec, o.inputs);
  if (!parts.input.input) {
    parts.arm.arm->stop();
    io.err << fmt::format("mdesc: error: cannot open input '{}': {}\n", o.input, parts.input.error);
    return false;
  }
  return open_recordings(o, arm_spec, parts, io);
}

void print_input_hint(const LiveOptions& o, const live::InputSpec& input_spec, Io& io) {
  if (input_spec.kind == live::InputSpec::Kind::kKeyboard) {
    io.err << "mdesc live: keys: w/s a/d r/f move x y z, i/k j/l u/o turn, space stops, g grasp, "
              "h release, q quits\n";
  }
  if (input_spec.kind == live::InputSpec::Kind::kNdjson && o.stdin_is_tty) {
    io.err << "mdesc live: reading commands from standard input, one JSON line each, e.g. "
              "{\"linear\":[0.05,0,0]} or {\"event\":\"grasp\"}; ^C stops\n";
  }
}

/// The exit status of a finished loop, with what ended it said on stderr.
int exit_status(const live::LoopReport& report, bool bag_closed, bool broken_pipe, Io& io) {
  switch (report.reason) {
    case live::StopReason::kStopFlag:
      // 128 + the signal's number, as a shell reports a process the signal ended (SIGINT: 130).
      return report.signal > 0 ? 128 + report.signal : kExitInterrupted;
    case live::StopReason::kInputLost:
      io.err << "mdesc: error: input lost: " << report.detail << '\n';
      return kExitInput;
    case live::StopReason::kDuration:
    case live::StopReason::kInputEnded:
      if (report.reason == live::StopReason::kInputEnded && !report.detail.empty())
        io.err << "mdesc live: input ended: " << report.detail << '\n';
      return bag_closed ? kExitOk : kExitInput;
    case live::StopReason::kSinkFailed:
      if (broken_pipe) return kExitOk;
      io.err << "mdesc: error: " << report.detail << '\n';
      return kExitInput;
    case live::StopReason::kException:
      io.err << "mdesc: error: " << report.detail << '\n';
      return kExitInput;
  }
  return kExitOk;
}

/// The options of the Safety group: clamps, timeouts, lateness.
void add_safety_options(CLI::App* sub, LiveOptions& o) {
  auto add = [sub](const std::string& name, double& value, const std::string& what) {
    sub->add_option(name, value, what)
        ->check(finite_nonnegative())
        ->default_val(value)
        ->group("Safety");
  };
  auto& safety = o.loop.safety;
  add("--max-linear", safety.max_linear, "Clamp on the commanded linear speed (m/s)");
  add("--max-angular", safety.max_angular, "Clamp on the commanded angular speed (rad/s)");
  add("--input-timeout", safety.input_timeout,
      "Zero velocity after this long without word from the input (s, 0 = never)");
  add("--arm-timeout", safety.arm_timeout,
      "Zero velocity after this long without a fresh arm pose (s, 0 = never)");
  add("--max-lateness", safety.max_lateness,
      "Zero velocity in a cycle that wakes this late after its deadline (s)");
  add("--connect-timeout", o.arms.ros.connect_timeout,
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
             o->inputs.spacenav.shaping.*field = v;
             o->inputs.ros.shaping.*field = v;
             if (field == &live::CommandShaping::linear_scale) o->inputs.keyboard.linear_speed = v;
             if (field == &live::CommandShaping::angular_scale)
               o->inputs.keyboard.angular_speed = v;
           },
           what)
        ->check(check)
        ->default_val(o->inputs.spacenav.shaping.*field)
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
         "--axis-map", o->axis_map,
         "spacenav: device axis behind vx,vy,vz,wx,wy,wz, each of x y z rx ry rz, '-' negates")
      ->default_str(o->axis_map)
      ->group(shaping)
      ->type_name("MAP");
  sub->add_option("--device-full-scale", o->inputs.spacenav.full_scale,
                  "spacenav: device units at full deflection (350 to 512 by model)")
      ->check(finite_positive())
      ->default_val(o->inputs.spacenav.full_scale)
      ->group(shaping);
  sub->add_option("--twist-topic", o->inputs.ros.topic, "ros input: the geometry_msgs/Twist topic")
      ->default_str(o->inputs.ros.topic)
      ->group(shaping)
      ->type_name("TOPIC");
}

}  // namespace

void setup_live(CLI::App& app, RunState& state) {
  auto o = std::make_shared<LiveOptions>();
  auto* sub = app.add_subcommand(
      "live",
      "Recognize intentions live: operator input in, arm velocity out, on a fixed-rate loop");
  add_task_arguments(sub, o->paths, WorldFrom::kArgument);
  sub->add_option("--input", o->input,
                  "Operator input: spacenav, ros (/spacenav/twist), keyboard (the terminal; keys "
                  "below), ndjson:- (standard input) or replay:FILE (a recorded trace, in real "
                  "time)")
      ->default_str("ndjson:-")
      ->type_name("SPEC");
  sub->add_option("--arm", o->arm,
                  "Arm: sim (a simulated JACO-like arm), ros[:ROBOT] (kinova-ros, default robot "
                  "j2n6s300) or none")
      ->default_str("sim")
      ->type_name("SPEC");
  sub->add_option("--rate", o->loop.rate_hz, "Loop rate (Hz); kinova-ros needs 100")
      ->check(finite_range(1.0, 1000.0))
      ->default_val(100.0);
  sub->add_option("--duration", o->loop.duration,
                  "Stop after this many seconds (0 = until the input ends or ^C)")
      ->check(finite_nonnegative())
      ->default_val(0.0);
  sub->add_option("--record", o->record,
                  "Write every cycle to this trace (NDJSON; score and eval read it)")
      ->type_name("NDJSON");
  sub->add_option(
         "--record-bag", o->record_bag,
         "Also write every cycle to this ROS 1 bag: command, arm velocity, pose, intention "
         "(builds with ROS)")
      ->type_name("BAG");
  add_choice<LiveFormat>(sub, "--format", o->format,
                         {{"text", LiveFormat::kText}, {"ndjson", LiveFormat::kNdjson}},
                         "Output: text (a live line on a TTY) or ndjson (one line per cycle)");
  sub->add_flag(
      "--realtime", o->loop.realtime,
      "Run the loop with SCHED_FIFO and locked memory (needs CAP_SYS_NICE or an rtprio limit)");
  add_recognizer_options(sub, o->recognizer);

  add_safety_options(sub, *o);
  add_shaping_options(sub, o);
  add_world_options(sub, o->paths, o->color);
  sub->footer(
      "Example (no hardware: the simulated arm follows a recorded trace):\n"
      "  mdesc live domains/kitchen.pddl examples/kitchen/kitchen.world.json \\\n"
      "      --input replay:examples/kitchen/pick-sponge.trace.ndjson\n"
      "\n"
      "The default input is ndjson:-, lines such as {\"linear\":[0.05,0,0]} or "
      "{\"event\":\"grasp\"}\n"
      "on standard input.\n"
      "\n"
      "--input keyboard reads keys from the terminal (raw mode, restored at the end): w/s +x/-x,\n"
      "a/d +y/-y, r/f +z/-z (arrows: up/down x, left/right y), i/k j/l u/o turn +/- about x y z,\n"
      "space stops, g grasp, h release, q ends the run (exit 0), ^C stops (130). A key moves its\n"
      "axis at --linear-scale or --angular-scale for 0.6 s, each auto-repeat of a held key until\n"
      "0.15 s after it: the arm stops soon after the key is let go. An idle keyboard is not a\n"
      "fault.\n"
      "\n"
      "A grasp or release commits what you were doing (the last action\n"
      "recognized from motion that it can end). The sim arm starts\n"
      "at the world's manipulator pose; the world frame is the arm's base frame. Cycle timing\n"
      "statistics go to stderr at the end. Exit status: 0 when the input or --duration ends,\n"
      "2 on usage or input errors (input or arm cannot be opened, the input lost mid-run), 128+N\n"
      "after signal N (130 after SIGINT; SIGTERM, SIGHUP, SIGQUIT, SIGUSR1, SIGALRM ... alike), "
      "the\n"
      "arm stopped first.");
  sub->final_callback([o, &state] {
    o->stdin_is_tty = ::isatty(0) == 1;
    state.exit_code = run_live(*o, state.io);
  });
}

int run_live(const LiveOptions& options, Io& io) {
  LiveOptions o = options;
  live::InputSpec input_spec;
  live::ArmSpec arm_spec;
  if (!parse_specs(o, input_spec, arm_spec, o.inputs, io)) return kExitInput;
  auto session = load_session(o.paths, io, o.color);
  if (!session) return kExitInput;
  if (session->world->manipulator) o.arms.sim.start = live::base_pose(*session->world->manipulator);
  if (!resolve_recognizer(o.recognizer, io)) return kExitInput;
  recognize::Engine engine(*session->task, *session->model, o.recognizer.engine);
  if (!replay_reads_through(o, *session, input_spec, io)) return kExitInput;
  if (!recordings_allowed(o, input_spec, io)) return kExitInput;

  // Before the parts: a ^C during a slow ROS connect still ends cleanly.
  live::SignalStop signals;
  LiveParts parts;
  if (!open_parts(o, arm_spec, input_spec, parts, io)) return kExitInput;
  print_input_hint(o, input_spec, io);

  // A lost input never comes back (a read error, a dead daemon, a replay that broke): the arm
  // is stopped and the run ends with exit 2 instead of commanding zero until ^C.
  o.loop.stop_when_input_lost = true;
  const double period = 1.0 / o.loop.rate_hz;
  live::RecognizerEngine adapter(engine, period);
  LivePrinter printer(o.format, adapter, io, use_color(o.color, io.out_is_tty, io));
  std::optional<live::RecognizerRecorder> recorder;
  std::optional<live::BagCycleSink> bag_recorder;
  std::vector<live::CycleSink*> sinks{&printer};
  if (parts.record) {
    recorder.emplace(
        parts.record.get(),
        live::TraceHeader{period, std::filesystem::path(o.paths.world).filename().string()},
        o.record);
    sinks.push_back(&*recorder);
  }
  if (parts.bag) {
    bag_recorder.emplace(*parts.bag, adapter, o.record_bag);
    sinks.push_back(&*bag_recorder);
  }
  io.err << fmt::format("mdesc live: {} -> {} at {:g} Hz, {} feasible actions\n",
                        parts.input.input->describe(), parts.arm.arm->describe(), o.loop.rate_hz,
                        adapter.feasible());
  io.err.flush();

  const live::LoopReport report =
      live::run_loop(*parts.input.input, *parts.arm.arm, adapter, sinks, o.loop, signals.flag());
  parts.arm.arm.reset();  // stopped by run_loop; a ROS node goes down here
  printer.finish();
  if (o.loop.realtime && !report.realtime_granted) {
    io.err << "mdesc live: warning: --realtime: SCHED_FIFO was not granted (needs CAP_SYS_NICE "
              "or an rtprio limit); ran with the normal scheduler\n";
  }
  io.err << live::report_text(report, o.loop.rate_hz);
  // The index is written last: until then a kill leaves a bag that `rosbag reindex` repairs.
  const bool bag_closed =
      !parts.bag || parts.bag->close() || report.reason == live::StopReason::kSinkFailed;
  if (!bag_closed)
    io.err << fmt::format("mdesc: error: closing '{}': {}\n", o.record_bag, parts.bag->error());
  return exit_status(report, bag_closed, printer.broken_pipe(), io);
}

}  // namespace mdesc::cli
