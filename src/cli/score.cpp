// `mdesc score DOMAIN [WORLD] TRACE...`: the feasible actions ranked for every sample of
// recorded traces (the writers are eval/score_output.hpp).

#include <fmt/format.h>

#include <algorithm>

#include "commands.hpp"
#include "mdesc/eval/plot.hpp"
#include "mdesc/eval/score_output.hpp"
#include "mdesc/eval/trace_runs.hpp"
#include "mdesc/ground/limits.hpp"
#include "output_file.hpp"
#include "session.hpp"
#include "subcommand.hpp"

namespace mdesc::cli {
namespace {

using eval::ScoreFormat;

struct ScoreOptions {
  SessionPaths paths;
  std::vector<std::string> traces;
  RecognizerCli recognizer;
  eval::ScoreOutputOptions shown;  ///< --format, --summary, --top
  std::string plot;                ///< --plot: the probability timeline of the one trace, as SVG
  unsigned jobs = 1;
  ColorMode color = ColorMode::kAuto;
  std::string output;  ///< -o: the result to this file instead of standard output
};

/// The traces and their sessions, checked before anything is scored; false: the reason is
/// printed.
bool resolve_traces(const ScoreOptions& o, SessionSet& sessions,
                    const std::vector<std::string>& traces, std::vector<eval::TraceJob>& jobs,
                    Io& io) {
  if (!o.plot.empty() && traces.size() != 1) {
    io.err << fmt::format("mdesc: error: --plot draws one trace; {} were given\n", traces.size());
    return false;
  }
  if (traces.empty()) {
    io.err << "mdesc: error: score needs DOMAIN WORLD TRACE... (or DOMAIN TRACE... whose headers "
              "name their world)\n";
    return false;
  }
  return trace_jobs(sessions, traces, jobs, io);
}

/// --format csv: the columns of every trace's rows, and the one header printed; false: the
/// reason is printed.
bool start_csv(const ScoreOptions& o, const std::vector<eval::TraceJob>& jobs, std::size_t& columns,
               Io& io) {
  std::vector<const ground::Task*> tasks;
  for (const eval::TraceJob& j : jobs) tasks.push_back(&*j.task->task);
  const auto counted = eval::score_csv_columns(o.shown.top, o.shown.summary, tasks);
  if (!counted) {
    input_error(io, counted.error());
    return false;
  }
  columns = *counted;
  io.out << eval::score_csv_header(o.shown.summary, jobs.size() > 1, columns);
  return true;
}

int run_score(const ScoreOptions& o, Io& io) {
  SessionPaths paths = o.paths;
  std::vector<std::string> traces = o.traces;
  world_may_be_a_trace(paths, traces);
  SessionSet sessions = session_set(paths, io, o.color);
  std::vector<eval::TraceJob> jobs;
  if (!resolve_traces(o, sessions, traces, jobs, io)) return kExitInput;
  RecognizerCli rec = o.recognizer;
  if (!resolve_recognizer(rec, io)) return kExitInput;
  if (std::count(traces.begin(), traces.end(), "-") > 1)
    return input_error(io, "standard input ('-') can be read only once");

  eval::ScoreRunOptions run;
  run.shown = o.shown;
  run.csv_columns = o.shown.top;
  if (o.shown.format == ScoreFormat::kCsv && !start_csv(o, jobs, run.csv_columns, io))
    return kExitInput;
  run.engine = rec.engine;
  run.jobs = o.jobs;
  run.color = use_color(o.color, io.err_is_tty, io);
  eval::Timeline timeline;
  if (!o.plot.empty()) run.timeline = &timeline;
  int code = kExitOk;
  eval::score_traces(jobs, run, [&](std::string_view out, std::string_view err, int status) {
    io.out << out;
    io.err_raw(run.color) << err;  // rendered diagnostics, safe already
    code = std::max(code, status);
    return static_cast<bool>(io.out);  // a broken pipe: start no further trace
  });
  if (!io.out) return code;  // broken pipe: stop quietly
  io.out.flush();
  if (!o.plot.empty() && code == kExitOk) {
    const std::string& path = traces.front();
    timeline.title =
        fmt::format("{} ({})", path == "-" ? "<stdin>" : path, o.recognizer.recognizer);
    if (!write_file(io, o.plot, eval::timeline_svg(timeline))) return kExitInput;
  }
  return code;
}

}  // namespace

void setup_score(CLI::App& app, RunState& state) {
  auto [o, sub] =
      add_task_subcommand<ScoreOptions>(app, "score", WorldFrom::kArgumentOrTraceHeaders);
  sub->add_option("TRACE", o->traces, "Traces (*.ndjson, *.csv; '-' reads standard input)")
      ->type_name("NDJSON|CSV");
  add_recognizer_options(sub, o->recognizer);
  sub->add_option("--top", o->shown.top, "Ranked actions shown per sample (0 = all feasible)")
      ->check(count_check())
      ->default_val(3);
  add_choice<ScoreFormat>(
      sub, "--format", o->shown.format,
      {{"text", ScoreFormat::kText}, {"ndjson", ScoreFormat::kNdjson}, {"csv", ScoreFormat::kCsv}},
      "Output format: text, ndjson or csv");
  sub->add_flag(
      "--summary", o->shown.summary,
      "Print segments of stable intention (start, end, intention) instead of every sample");
  sub->add_option("--plot", o->plot,
                  "Draw the trace's action probabilities over time to FILE.svg (one trace only)")
      ->type_name("SVG");
  add_jobs_option(sub, o->jobs, "Score this many traces at once");
  add_world_options(sub, o->paths, o->color);
  finish_subcommand(sub, state, o->output, "the scores", [o](Io& io) { return run_score(*o, io); });
}

}  // namespace mdesc::cli
