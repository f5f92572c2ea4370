#include "explain.hpp"

#include <fmt/format.h>

#include <cmath>
#include <map>

#include "mdesc/recognize/explain.hpp"
#include "output_file.hpp"
#include "trace_runner.hpp"

namespace mdesc::cli {
namespace {

/// Runs the trace up to --at and keeps the engine's state there.
class StopAt final : public TraceListener {
 public:
  explicit StopAt(double at) : at_(at) {}
  void on_sample(const recognize::Engine&, const trace::TraceRecord& r) override {
    if (r.t >= at_ - 1e-9) {
      done_ = true;
      sample_.t = r.t;
      sample_.p_WE = r.position_W;
      sample_.v_WE = r.linear_W;
      sample_.w_WE = r.angular_W.value_or(Eigen::Vector3d::Zero());
      sample_.dt = r.dt > 0 ? r.dt : 0.01;
    }
  }
  bool done() const override { return done_; }
  recognize::Sample sample_;
  bool done_ = false;

 private:
  double at_;
};

/// The engine at the moment of --trace/--at: the trace run up to its first sample at or after
/// --at, and that sample.
int moment_from_trace(const ExplainOptions& o, recognize::Engine& engine,
                      const recognize::EngineOptions& eo, recognize::Sample& sample, Io& io) {
  if (!std::isfinite(*o.at)) {
    io.err << "mdesc: error: --at takes a finite time in seconds\n";
    return kExitInput;
  }
  StopAt stop(*o.at);
  std::string err;
  TraceRunOptions ro;
  ro.max_gap = eo.max_gap;
  ro.color = use_color(o.color, io.err_is_tty, io);
  if (int code = run_trace(engine, o.trace, ro, stop, err); code != kExitOk) {
    io.err_raw(ro.color) << err;  // rendered diagnostics, safe already
    return code;
  }
  if (!stop.done_) {
    io.err << fmt::format("mdesc: error: '{}' has no sample at or after t = {} s\n", o.trace,
                          *o.at);
    return kExitInput;
  }
  sample = stop.sample_;
  return kExitOk;
}

/// The engine after one sample: the command of --linear/--angular at --position (default: the
/// world's manipulator), in the world's initial state.
int moment_from_command(const ExplainOptions& o, const Session& session, recognize::Engine& engine,
                        recognize::Sample& sample, Io& io) {
  if (o.position.size() == 3)
    sample.p_WE = Eigen::Vector3d(o.position[0], o.position[1], o.position[2]);
  else if (session.world->manipulator)
    sample.p_WE = session.world->manipulator->p_WE;
  if (o.linear.size() == 3) sample.v_WE = Eigen::Vector3d(o.linear[0], o.linear[1], o.linear[2]);
  if (o.angular.size() == 3)
    sample.w_WE = Eigen::Vector3d(o.angular[0], o.angular[1], o.angular[2]);
  if (!sample.p_WE.allFinite() || !sample.v_WE.allFinite() || !sample.w_WE.allFinite()) {
    io.err << "mdesc: error: --position, --linear and --angular take finite numbers\n";
    return kExitInput;
  }
  sample.dt = 0.01;
  engine.step(sample);
  return kExitOk;
}

/// The moment to explain: the engine's state and the sample, from the trace or the command.
int reach_moment(const ExplainOptions& o, const Session& session,
                 const recognize::EngineOptions& eo, std::optional<recognize::Engine>& engine,
                 recognize::Sample& sample, Io& io) {
  engine.emplace(*session.task, *session.model, eo);
  if (!o.trace.empty()) return moment_from_trace(o, *engine, eo, sample, io);
  return moment_from_command(o, session, *engine, sample, io);
}

}  // namespace

void setup_explain(CLI::App& app, RunState& state) {
  auto o = std::make_shared<ExplainOptions>();
  auto* sub = app.add_subcommand("explain", "Say in plain words why an action is (not) recognized");
  add_task_arguments(sub, o->paths, WorldFrom::kArgument);
  sub->add_option("ACTION", o->action, "Grounded action, e.g. \"pick sponge1 table1 jaco\"")
      ->required();
  auto* lin = sub->add_option("--linear", o->linear, "Commanded linear velocity VX VY VZ (m/s)")
                  ->expected(3);
  sub->add_option("--angular", o->angular, "Commanded angular velocity WX WY WZ (rad/s)")
      ->expected(3);
  sub->add_option("--position", o->position,
                  "End-effector position X Y Z (m); default: the world's manipulator")
      ->expected(3);
  auto* tr =
      sub->add_option("--trace", o->trace, "Take the command and the state from this trace ...")
          ->type_name("NDJSON|CSV");
  auto* at = sub->add_option("--at", o->at, "... at the first sample at or after this time (s)");
  tr->needs(at);
  at->needs(tr);
  tr->excludes(lin);
  add_recognizer_options(sub, o->recognizer);
  add_choice<ExplainFormat>(sub, "--format", o->format,
                            {{"text", ExplainFormat::kText}, {"json", ExplainFormat::kJson}},
                            "Output format: text or json");
  add_world_options(sub, o->paths, o->color);
  sub->footer(
      "Examples:\n"
      "  mdesc explain domains/kitchen.pddl examples/kitchen/kitchen.world.json \\\n"
      "      \"pick sponge1 table1 jaco\" --linear 0.05 0.05 -0.1\n"
      "  mdesc explain domains/kitchen.pddl examples/kitchen/kitchen.world.json \\\n"
      "      \"place sponge1 table1 jaco\" --trace examples/kitchen/pick-sponge.trace.ndjson --at "
      "2.5\n"
      "\n"
      "Exit status: 0 success (whether or not the action is feasible), 2 usage or input error.");
  add_output_option(sub, o->output, "the explanation");
  sub->final_callback([o, &state] {
    state.exit_code =
        run_with_output(o->output, state.io, [&](Io& io) { return run_explain(*o, io); });
  });
}

int run_explain(const ExplainOptions& o, Io& io) {
  auto session = load_session(o.paths, io, o.color);
  if (!session) return kExitInput;
  RecognizerCli rec = o.recognizer;
  if (!resolve_recognizer(rec, io)) return kExitInput;
  std::optional<recognize::Engine> engine;
  recognize::Sample sample;
  if (int code = reach_moment(o, *session, rec.engine, engine, sample, io); code != kExitOk)
    return code;
  const auto result = recognize::explain(*engine, session->sm, sample, o.action);
  if (!result.explanation) {
    io.err << fmt::format("mdesc: error: {}\n", result.error);
    return kExitInput;
  }
  io.out << (o.format == ExplainFormat::kJson
                 ? recognize::render_explanation_json(*result.explanation)
                 : recognize::render_explanation_text(*result.explanation));
  return kExitOk;
}

}  // namespace mdesc::cli
