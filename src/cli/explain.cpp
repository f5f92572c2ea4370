// `mdesc explain DOMAIN WORLD ACTION`: why an action is (not) recognized at one moment, from
// a command given as numbers or from a trace (recognize/moment.hpp, recognize/explain.hpp).

#include "mdesc/recognize/explain.hpp"

#include <fmt/format.h>

#include <cmath>

#include "commands.hpp"
#include "mdesc/recognize/moment.hpp"
#include "mdesc/recognize/replay.hpp"
#include "session.hpp"
#include "subcommand.hpp"

namespace mdesc::cli {
namespace {

enum class ExplainFormat { kText, kJson };

struct ExplainOptions {
  SessionPaths paths;
  std::string action;
  std::vector<double> linear, angular, position;  ///< 3 values each when given
  std::string trace;
  std::optional<double> at;
  RecognizerCli recognizer;
  ExplainFormat format = ExplainFormat::kText;
  ColorMode color = ColorMode::kAuto;
  std::string output;  ///< -o: the result to this file instead of standard output
};

std::optional<Eigen::Vector3d> vector_of(const std::vector<double>& v) {
  if (v.size() != 3) return std::nullopt;
  return Eigen::Vector3d(v[0], v[1], v[2]);
}

/// The moment to explain: the engine's state and the sample, from the trace or the command.
int reach_moment(const ExplainOptions& o, const Session& session, recognize::Engine& engine,
                 const recognize::EngineOptions& eo, recognize::Sample& sample, Io& io) {
  if (o.trace.empty()) {
    const recognize::Command command{vector_of(o.position), vector_of(o.linear),
                                     vector_of(o.angular)};
    if (recognize::moment_from_command(engine, *session.world, command, sample)) return kExitOk;
    return input_error(io, "--position, --linear and --angular take finite numbers");
  }
  if (!std::isfinite(*o.at)) return input_error(io, "--at takes a finite time in seconds");
  recognize::ReplayOptions ro;
  ro.max_gap = eo.max_gap;
  recognize::TraceMoment m = recognize::moment_from_trace(engine, o.trace, *o.at, ro);
  if (m.replay_error) {
    const bool color = use_color(o.color, io.err_is_tty, io);
    io.err_raw(color) << recognize::render_replay_error(*m.replay_error, color);  // safe already
    return kExitInput;
  }
  if (!m.sample) return input_error(io, m.sample.error());
  sample = *m.sample;
  return kExitOk;
}

int run_explain(const ExplainOptions& o, Io& io) {
  auto session = load_session(o.paths, io, o.color);
  if (!session) return kExitInput;
  RecognizerCli rec = o.recognizer;
  if (!resolve_recognizer(rec, io)) return kExitInput;
  recognize::Engine engine(*session->task, *session->model, rec.engine);
  recognize::Sample sample;
  if (int code = reach_moment(o, *session, engine, rec.engine, sample, io); code != kExitOk)
    return code;
  const auto explained = recognize::explain(engine, session->sm, sample, o.action);
  if (!explained) return input_error(io, explained.error());
  io.out << (o.format == ExplainFormat::kJson ? recognize::render_explanation_json(*explained)
                                              : recognize::render_explanation_text(*explained));
  return kExitOk;
}

}  // namespace

void setup_explain(CLI::App& app, RunState& state) {
  auto [o, sub] = add_task_subcommand<ExplainOptions>(app, "explain", WorldFrom::kArgument);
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
  finish_subcommand(sub, state, o->output, "the explanation",
                    [o](Io& io) { return run_explain(*o, io); });
}

}  // namespace mdesc::cli
