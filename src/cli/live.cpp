#include "live.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <optional>
#include <vector>

#include "mdesc/live/bag.hpp"
#include "mdesc/live/record.hpp"
#include "mdesc/live/signal.hpp"
#include "mdesc/recognize/replay.hpp"
#include "safe_text.hpp"

namespace mdesc::cli {
namespace {

/// What one operator event did to the engine in this cycle.
struct EventOutcome {
  live::OperatorEvent event = live::OperatorEvent::kGrasp;
  std::optional<std::string> commit;  ///< committed action; empty: intention was uncertain
  std::size_t feasible_after = 0;
};

/// The recognizer of `score` behind the loop's engine interface. Each cycle is one sample in
/// the world frame W, taken to be the robot base frame B, applied through the trace replay of
/// `score` (recognize::Replay): objects, the sample, events (grasp and release commit what the
/// operator was doing), then explicit commits.
class RecognizerEngine final : public live::IntentionEngine, private recognize::TraceListener {
 public:
  RecognizerEngine(recognize::Engine& engine, double period)
      : engine_(engine), period_(period), replay_(engine, *this) {
    outcomes_.reserve(8);
  }

  live::Intention step(const live::CycleInput& in) override {
    outcomes_.clear();
    commits_.clear();
    errors_.clear();
    live::Intention out;
    out_ = &out;
    trace::TraceRecord r;
    r.t = in.t;
    r.objects.assign(in.objects.begin(), in.objects.end());
    r.has_sample = true;
    r.position_W = in.pose.p_BE;
    r.linear_W = in.velocity.v_B;
    r.angular_W = in.velocity.w_B;
    // Nominal times: one period per cycle, more when deadlines were skipped (a long stall is
    // a gap: reported, no evidence).
    r.dt = last_t_ ? in.t - *last_t_ : period_;
    last_t_ = in.t;
    apply(r);
    // The intention after the sample, before what the events commit (as `score` prints it).
    for (const live::OperatorEvent e : in.events) {
      trace::TraceRecord ev;
      ev.t = in.t;
      ev.event =
          e == live::OperatorEvent::kGrasp ? trace::EventKind::kGrasp : trace::EventKind::kRelease;
      apply(ev);
    }
    for (const std::string& c : in.commits) {
      trace::TraceRecord cr;
      cr.t = in.t;
      cr.commit = c;
      apply(cr);
    }
    out_ = nullptr;
    return out;
  }

  /// The events of the cycle just stepped and what they committed.
  const std::vector<EventOutcome>& outcomes() const { return outcomes_; }
  /// The explicit commits of the cycle just stepped: what each committed, feasible after.
  const std::vector<std::pair<std::string, std::size_t>>& commits() const { return commits_; }
  /// Problems of the cycle just stepped (an unknown object, a commit that is not applicable).
  const std::vector<std::string>& errors() const { return errors_; }
  std::size_t feasible() const { return engine_.feasible().size(); }

 private:
  void apply(const trace::TraceRecord& r) {
    if (auto e = replay_.apply(r)) errors_.push_back(fmt::format("t = {:.3f} s: {}", r.t, *e));
  }
  void on_sample(const recognize::Engine& e, const trace::TraceRecord&) override {
    if (const auto i = e.intention()) {
      out_->action = e.name(*i);
      out_->p = e.scores()[*i].p;
    } else if (const auto top = e.top()) {
      out_->p = e.scores()[*top].p;  // how far the best one is from the threshold
    }
  }
  void on_commit(const recognize::Engine& e, const trace::TraceRecord&,
                 const std::optional<trace::EventKind>& event,
                 const std::optional<recognize::CommitResult>& commit) override {
    if (!event) {
      if (commit) commits_.emplace_back(e.name(commit->action), commit->feasible_after);
      return;
    }
    EventOutcome o{*event == trace::EventKind::kGrasp ? live::OperatorEvent::kGrasp
                                                      : live::OperatorEvent::kRelease,
                   std::nullopt, e.feasible().size()};
    if (commit) {
      o.commit = e.name(commit->action);
      o.feasible_after = commit->feasible_after;
      out_->commit = o.commit;
    }
    outcomes_.push_back(std::move(o));
  }

  recognize::Engine& engine_;
  double period_;
  recognize::Replay replay_;
  std::optional<double> last_t_;
  live::Intention* out_ = nullptr;
  std::vector<EventOutcome> outcomes_;
  std::vector<std::pair<std::string, std::size_t>> commits_;
  std::vector<std::string> errors_;
};

/// The recorder, minus commit lines that an event line already implies: `score` commits the
/// intention on a recorded grasp/release, so writing the commit too would commit it twice.
class LiveRecorder final : public live::CycleSink {
 public:
  LiveRecorder(std::FILE* file, const live::TraceHeader& header, std::string path)
      : rec_(file, header), path_(std::move(path)) {}
  bool on_cycle(const live::CycleRecord& c) override {
    if (!c.intention.commit || c.input.events.empty()) return rec_.on_cycle(c);
    live::CycleRecord copy = c;
    copy.intention.commit.reset();
    return rec_.on_cycle(copy);
  }
  std::string error() const override {
    return fmt::format("writing '{}': {}", path_, rec_.error());
  }

 private:
  live::TraceRecorder rec_;
  std::string path_;
};

std::string fault_list(live::FaultSet faults, std::string_view sep) {
  std::string s;
  for (std::size_t f = 0; f < live::kFaultCount; ++f) {
    if (!faults.has(static_cast<live::Fault>(f))) continue;
    if (!s.empty()) s += sep;
    s += live::to_string(static_cast<live::Fault>(f));
  }
  return s;
}

std::string json_vec(const Eigen::Vector3d& v) {
  return fmt::format("[{},{},{}]", json_number(v.x()), json_number(v.y()), json_number(v.z()));
}

/// The events of this cycle and what they did: none when the engine did not step (no pose).
const std::vector<EventOutcome>& cycle_outcomes(const live::CycleRecord& c,
                                                const RecognizerEngine& engine) {
  static const std::vector<EventOutcome> kNone;
  return c.pose_valid ? engine.outcomes() : kNone;
}

/// One cycle as the JSON object of `--format ndjson` (no newline), appended to `buf`; the bag
/// recording carries the same text.
void format_cycle_json(const live::CycleRecord& c, const std::vector<EventOutcome>& out,
                       const RecognizerEngine& engine, fmt::memory_buffer& buf) {
  auto it = std::back_inserter(buf);
  const auto& v = c.input.velocity;
  fmt::format_to(
      it, "{{\"t\":{},\"intention\":{},\"p\":{},\"linear\":{},\"angular\":{},\"faults\":[",
      json_number(c.input.t), c.intention.action ? json_string(*c.intention.action) : "null",
      json_number(c.intention.p), json_vec(v.v_B), json_vec(v.w_B));
  bool first = true;
  for (std::size_t f = 0; f < live::kFaultCount; ++f) {
    if (!c.faults.has(static_cast<live::Fault>(f))) continue;
    fmt::format_to(it, "{}\"{}\"", first ? "" : ",", live::to_string(static_cast<live::Fault>(f)));
    first = false;
  }
  fmt::format_to(it, "]");
  if (!c.input.events.empty()) {
    fmt::format_to(it, ",\"events\":[");
    for (std::size_t i = 0; i < c.input.events.size(); ++i) {
      fmt::format_to(it, "{}{{\"event\":\"{}\"", i ? "," : "", live::to_string(c.input.events[i]));
      if (i < out.size() && out[i].commit) {
        fmt::format_to(it, ",\"commit\":{},\"feasible\":{}}}", json_string(*out[i].commit),
                       out[i].feasible_after);
      } else if (i < out.size()) {
        fmt::format_to(it, ",\"unresolved\":true}}");
      } else {
        fmt::format_to(it, ",\"ignored\":\"no arm pose yet\"}}");
      }
    }
    fmt::format_to(it, "]");
  }
  // Explicit commits of the cycle (a replayed trace's commit lines), after its events.
  if (c.pose_valid && !engine.commits().empty()) {
    fmt::format_to(it, ",\"commits\":[");
    for (std::size_t i = 0; i < engine.commits().size(); ++i)
      fmt::format_to(it, "{}{{\"commit\":{},\"feasible\":{}}}", i ? "," : "",
                     json_string(engine.commits()[i].first), engine.commits()[i].second);
    fmt::format_to(it, "]");
  }
  fmt::format_to(it, "}}");
}

/// The bag recording (--record-bag): each cycle's messages, with the ndjson line as the intention.
class LiveBagRecorder final : public live::CycleSink {
 public:
  LiveBagRecorder(live::BagRecorder& bag, const RecognizerEngine& engine, std::string path)
      : bag_(bag), engine_(engine), path_(std::move(path)) {}
  bool on_cycle(const live::CycleRecord& c) override {
    buf_.clear();
    format_cycle_json(c, cycle_outcomes(c, engine_), engine_, buf_);
    return bag_.record(c, std::string_view(buf_.data(), buf_.size()));
  }
  std::string error() const override {
    return fmt::format("writing '{}': {}", path_, bag_.error());
  }

 private:
  live::BagRecorder& bag_;
  const RecognizerEngine& engine_;
  std::string path_;
  fmt::memory_buffer buf_;
};

/// Prints every cycle (ndjson), or the intention as text: one line rewritten in place on a
/// TTY, else a line whenever the intention or the faults change. Input notices go to stderr.
class LivePrinter final : public live::CycleSink {
 public:
  LivePrinter(LiveFormat format, const RecognizerEngine& engine, Io& io, bool color)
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
  const std::vector<EventOutcome>& outcomes(const live::CycleRecord& c) const {
    return cycle_outcomes(c, engine_);
  }

  void ndjson(const live::CycleRecord& c) {
    format_cycle_json(c, outcomes(c), engine_, buf_);
    buf_.push_back('\n');
  }

  void text(const live::CycleRecord& c) {
    auto it = std::back_inserter(buf_);
    const std::string name = escape_unsafe(c.intention.action.value_or("uncertain"));
    const std::string faults = fault_list(c.faults, ",");
    const auto& out = outcomes(c);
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
  const RecognizerEngine& engine_;
  Io& io_;
  bool color_, tty_;
  bool raw_;  ///< text on a terminal: written unfiltered, names escaped here
  fmt::memory_buffer buf_;
  bool printed_ = false, broken_ = false;
  double last_draw_ = 0;
  std::string last_name_, last_faults_;
};

std::string micros(double s) { return fmt::format("{:.0f} us", s * 1e6); }

void print_report(const live::LoopReport& r, double rate, Io& io) {
  io.err << fmt::format(
      "mdesc live: {} cycles at {:g} Hz in {:.2f} s ({}); missed deadlines {}, overruns {}, "
      "zero-velocity cycles {}, clamped {}\n",
      r.cycles, rate, r.elapsed, live::to_string(r.reason), r.missed_deadlines, r.overruns,
      r.zeroed_cycles, r.clamped_cycles);
  io.err << fmt::format("mdesc live: work p50 {} p99 {} max {}; jitter p50 {} p99 {} max {}\n",
                        micros(r.work.p50), micros(r.work.p99), micros(r.work.max),
                        micros(r.jitter.p50), micros(r.jitter.p99), micros(r.jitter.max));
  std::string faults;
  for (std::size_t f = 0; f < live::kFaultCount; ++f) {
    if (r.fault_cycles[f] == 0) continue;
    faults += fmt::format("{}{} {}", faults.empty() ? "" : ", ",
                          live::to_string(static_cast<live::Fault>(f)), r.fault_cycles[f]);
  }
  if (!faults.empty()) io.err << "mdesc live: cycles per fault: " << faults << '\n';
}

/// The first of `paths` that is the same file (device and inode) as `path`, if any.
std::optional<std::string> same_file_as(const std::string& path,
                                        const std::vector<std::string>& paths) {
  struct stat target {};
  if (::stat(path.c_str(), &target) != 0) return std::nullopt;  // not there yet: nothing to lose
  for (const std::string& p : paths) {
    struct stat st {};
    if (!p.empty() && p != "-" && ::stat(p.c_str(), &st) == 0 && st.st_dev == target.st_dev &&
        st.st_ino == target.st_ino)
      return p;
  }
  return std::nullopt;
}

/// Opens the --record trace for writing. Non-blocking, so that a FIFO without a reader is an
/// error (ENXIO) rather than a loop that never starts.
std::FILE* open_recording(const std::string& path, std::string& error) {
  const int fd =
      ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_NONBLOCK | O_CLOEXEC | O_NOCTTY, 0666);
  if (fd < 0) {
    error =
        errno == ENXIO ? std::string("it is a FIFO that no process reads") : std::strerror(errno);
    return nullptr;
  }
  std::FILE* f = ::fdopen(fd, "w");
  if (!f) {
    error = std::strerror(errno);
    ::close(fd);
  }
  return f;
}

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

}  // namespace

void setup_live(CLI::App& app, RunState& state) {
  auto o = std::make_shared<LiveOptions>();
  auto* sub = app.add_subcommand(
      "live",
      "Recognize intentions live: operator input in, arm velocity out, on a fixed-rate loop");
  sub->add_option("DOMAIN", o->paths.domain, "PDDL domain file")->required()->type_name("PDDL");
  sub->add_option("WORLD", o->paths.world, "World: a *.world.json file or a PDDL problem")
      ->required()
      ->type_name("JSON|PDDL");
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
  const std::map<std::string, LiveFormat> formats{{"text", LiveFormat::kText},
                                                  {"ndjson", LiveFormat::kNdjson}};
  sub->add_option("--format", o->format,
                  "Output: text (a live line on a TTY) or ndjson (one line per cycle)")
      ->transform(CLI::CheckedTransformer(formats, CLI::ignore_case))
      ->default_str("text");
  sub->add_flag(
      "--realtime", o->loop.realtime,
      "Run the loop with SCHED_FIFO and locked memory (needs CAP_SYS_NICE or an rtprio limit)");
  add_recognizer_options(sub, o->recognizer);

  const char* safety = "Safety";
  const CLI::Validator nonneg = finite_nonnegative();
  sub->add_option("--max-linear", o->loop.safety.max_linear,
                  "Clamp on the commanded linear speed (m/s)")
      ->check(nonneg)
      ->default_val(o->loop.safety.max_linear)
      ->group(safety);
  sub->add_option("--max-angular", o->loop.safety.max_angular,
                  "Clamp on the commanded angular speed (rad/s)")
      ->check(nonneg)
      ->default_val(o->loop.safety.max_angular)
      ->group(safety);
  sub->add_option("--input-timeout", o->loop.safety.input_timeout,
                  "Zero velocity after this long without word from the input (s, 0 = never)")
      ->check(nonneg)
      ->default_val(o->loop.safety.input_timeout)
      ->group(safety);
  sub->add_option("--arm-timeout", o->loop.safety.arm_timeout,
                  "Zero velocity after this long without a fresh arm pose (s, 0 = never)")
      ->check(nonneg)
      ->default_val(o->loop.safety.arm_timeout)
      ->group(safety);
  sub->add_option("--max-lateness", o->loop.safety.max_lateness,
                  "Zero velocity in a cycle that wakes this late after its deadline (s)")
      ->check(nonneg)
      ->default_val(o->loop.safety.max_lateness)
      ->group(safety);
  sub->add_option("--connect-timeout", o->arms.ros.connect_timeout,
                  "ros arm: time to wait for the ROS master and the driver (s)")
      ->check(nonneg)
      ->default_val(o->arms.ros.connect_timeout)
      ->group(safety);

  const char* shaping = "Input shaping";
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
  sub->add_option("--full-scale", o->inputs.spacenav.full_scale,
                  "spacenav: device units at full deflection (350 to 512 by model)")
      ->check(finite_positive())
      ->default_val(o->inputs.spacenav.full_scale)
      ->group(shaping);
  sub->add_option("--twist-topic", o->inputs.ros.topic, "ros input: the geometry_msgs/Twist topic")
      ->default_str(o->inputs.ros.topic)
      ->group(shaping)
      ->type_name("TOPIC");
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
  if (session->world->manipulator) {
    o.arms.sim.start.p_BE = session->world->manipulator->p_WE;
    o.arms.sim.start.q_BE = session->world->manipulator->q_WE;
  }
  if (!resolve_recognizer(o.recognizer, io)) return kExitInput;
  recognize::Engine engine(*session->task, *session->model, o.recognizer.engine);
  // (Only a regular file: anything else, or a file that cannot be opened, is left to
  // open_input, which names the input and never blocks on a FIFO.)
  std::error_code regular_ec;
  if (input_spec.kind == live::InputSpec::Kind::kReplay &&
      std::filesystem::is_regular_file(input_spec.argument, regular_ec) &&
      std::ifstream(input_spec.argument).good()) {
    // The replay read through once before the arm moves, by the replay of `score`: a commit
    // that is not applicable, or an object the world lacks, is an input error naming its line.
    recognize::Engine dry(*session->task, *session->model, o.recognizer.engine);
    recognize::TraceListener quiet;
    recognize::ReplayOptions ro;
    ro.max_gap = o.recognizer.engine.max_gap;
    if (auto out = recognize::replay_trace(dry, input_spec.argument, ro, quiet); out.error) {
      io.err << out.error->to_string();
      return kExitInput;
    }
  }

  if (!o.record_bag.empty() && !live::built_with_rosbag()) {
    io.err << "mdesc: error: --record-bag needs a build with ROS 1 (Debian: librosbag-storage-dev "
              "and the ROS packages of scripts/deps.sh test); this mdesc was built without it\n";
    return kExitInput;
  }
  // A recording over a file this run reads would destroy it before it is read.
  const std::vector<std::string> read_paths{
      o.paths.domain, o.paths.world, o.paths.geometry,
      input_spec.kind == live::InputSpec::Kind::kReplay ? input_spec.argument : std::string()};
  for (const auto& [option, path] :
       {std::pair{"--record", o.record}, std::pair{"--record-bag", o.record_bag}}) {
    if (path.empty()) continue;
    if (const auto same = same_file_as(path, read_paths)) {
      io.err << fmt::format(
          "mdesc: error: {} '{}' is the input '{}'; recording over it would destroy it\n", option,
          path, *same);
      return kExitInput;
    }
  }
  if (!o.record.empty() && o.record == o.record_bag) {
    io.err << fmt::format("mdesc: error: --record and --record-bag name the same file '{}'\n",
                          o.record);
    return kExitInput;
  }

  // Before the parts: a ^C during a slow ROS connect still ends cleanly.
  live::SignalStop signals;
  auto arm = live::open_arm(arm_spec, o.arms);
  if (!arm.arm) {
    io.err << fmt::format("mdesc: error: cannot open arm '{}': {}\n", o.arm, arm.error);
    return kExitInput;
  }
  auto input = live::open_input(input_spec, o.inputs);
  if (!input.input) {
    arm.arm->stop();
    io.err << fmt::format("mdesc: error: cannot open input '{}': {}\n", o.input, input.error);
    return kExitInput;
  }

  // The recordings are created (an existing one truncated) only now that the arm and the
  // input are open: a typo in --input or a daemon that is not running leaves the last
  // recording as it was (docs/hardening.md).
  std::FILE* record = nullptr;
  if (!o.record.empty()) {
    std::string error;
    record = open_recording(o.record, error);
    if (!record) {
      arm.arm->stop();
      io.err << fmt::format("mdesc: error: cannot write '{}': {}\n", o.record, error);
      return kExitInput;
    }
  }
  struct FileCloser {
    std::FILE*& f;
    ~FileCloser() {
      if (f) std::fclose(f);
    }
  } closer{record};
  std::unique_ptr<live::BagRecorder> bag;
  if (!o.record_bag.empty()) {
    std::string error;
    live::BagOptions bag_options;
    bag_options.robot = arm_spec.robot.empty() ? o.arms.ros.robot : arm_spec.robot;
    bag = live::BagRecorder::open(o.record_bag, bag_options, error);
    if (!bag) {
      arm.arm->stop();
      io.err << fmt::format("mdesc: error: --record-bag: cannot write '{}': {}\n", o.record_bag,
                            error);
      return kExitInput;
    }
  }
  if (input_spec.kind == live::InputSpec::Kind::kKeyboard) {
    io.err << "mdesc live: keys: w/s a/d r/f move x y z, i/k j/l u/o turn, space stops, g grasp, "
              "h release, q quits\n";
  }
  if (input_spec.kind == live::InputSpec::Kind::kNdjson && o.stdin_is_tty) {
    io.err << "mdesc live: reading commands from standard input, one JSON line each, e.g. "
              "{\"linear\":[0.05,0,0]} or {\"event\":\"grasp\"}; ^C stops\n";
  }

  // A lost input never comes back (a read error, a dead daemon, a replay that broke): the arm
  // is stopped and the run ends with exit 2 instead of commanding zero until ^C.
  o.loop.stop_when_input_lost = true;
  const double period = 1.0 / o.loop.rate_hz;
  RecognizerEngine adapter(engine, period);
  LivePrinter printer(o.format, adapter, io, use_color(o.color, io.out_is_tty, io));
  std::optional<LiveRecorder> recorder;
  std::optional<LiveBagRecorder> bag_recorder;
  std::vector<live::CycleSink*> sinks{&printer};
  if (record) {
    recorder.emplace(
        record, live::TraceHeader{period, std::filesystem::path(o.paths.world).filename().string()},
        o.record);
    sinks.push_back(&*recorder);
  }
  if (bag) {
    bag_recorder.emplace(*bag, adapter, o.record_bag);
    sinks.push_back(&*bag_recorder);
  }
  io.err << fmt::format("mdesc live: {} -> {} at {:g} Hz, {} feasible actions\n",
                        input.input->describe(), arm.arm->describe(), o.loop.rate_hz,
                        adapter.feasible());
  io.err.flush();

  const live::LoopReport report =
      live::run_loop(*input.input, *arm.arm, adapter, sinks, o.loop, signals.flag());
  arm.arm.reset();  // stopped by run_loop; a ROS node goes down here
  printer.finish();
  if (o.loop.realtime && !report.realtime_granted) {
    io.err << "mdesc live: warning: --realtime: SCHED_FIFO was not granted (needs CAP_SYS_NICE "
              "or an rtprio limit); ran with the normal scheduler\n";
  }
  print_report(report, o.loop.rate_hz, io);
  // The index is written last: until then a kill leaves a bag that `rosbag reindex` repairs.
  const bool bag_closed = !bag || bag->close() || report.reason == live::StopReason::kSinkFailed;
  if (!bag_closed)
    io.err << fmt::format("mdesc: error: closing '{}': {}\n", o.record_bag, bag->error());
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
      if (printer.broken_pipe()) return kExitOk;
      io.err << "mdesc: error: " << report.detail << '\n';
      return kExitInput;
    case live::StopReason::kException:
      io.err << "mdesc: error: " << report.detail << '\n';
      return kExitInput;
  }
  return kExitOk;
}

}  // namespace mdesc::cli
