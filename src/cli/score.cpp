// `mdesc score DOMAIN [WORLD] TRACE...`: the feasible actions ranked for every sample of
// recorded traces (the writers are eval/score_output.hpp).

#include <fmt/format.h>

#include <algorithm>

#include "commands.hpp"
#include "mdesc/eval/jobs.hpp"
#include "mdesc/eval/plot.hpp"
#include "mdesc/eval/score_output.hpp"
#include "mdesc/ground/limits.hpp"
#include "output_file.hpp"
#include "session.hpp"
#include "subcommand.hpp"
#include "timeline_recorder.hpp"
#include "trace_runner.hpp"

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
                    const std::vector<std::string>& traces, std::vector<Session*>& session_of,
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
  for (const auto& t : traces) {  // resolved before any thread starts
    session_of.push_back(sessions.for_trace(t));
    if (!session_of.back()) return false;
  }
  return true;
}

int run_score(const ScoreOptions& o, Io& io) {
  SessionPaths paths = o.paths;
  std::vector<std::string> traces = o.traces;
  world_may_be_a_trace(paths, traces);
  SessionSet sessions(paths, io, o.color);
  std::vector<Session*> session_of;
  if (!resolve_traces(o, sessions, traces, session_of, io)) return kExitInput;
  RecognizerCli rec = o.recognizer;
  if (!resolve_recognizer(rec, io)) return kExitInput;
  const recognize::EngineOptions eo = rec.engine;
  const bool many = traces.size() > 1;
  if (std::count(traces.begin(), traces.end(), "-") > 1)
    return input_error(io, "standard input ('-') can be read only once");

  // CSV: one header for every trace.
  std::size_t csv_columns = o.shown.top;
  if (o.shown.format == ScoreFormat::kCsv) {
    try {
      std::vector<const ground::Task*> tasks;
      for (const Session* s : session_of) tasks.push_back(&*s->task);
      csv_columns = eval::score_csv_columns(o.shown.top, o.shown.summary, tasks);
    } catch (const ground::GroundingLimitExceeded& e) {
      return input_error(io,
                         fmt::format("{}; give --top N for a CSV of N ranked actions", e.what()));
    }
    io.out << eval::score_csv_header(o.shown.summary, many, csv_columns);
  }

  struct Result {
    fmt::memory_buffer out;
    std::string err;
    int code = kExitOk;
  };
  eval::Timeline timeline;
  // One at a time, a trace's output streams out as it is made; several at once, each trace's
  // output is kept until the traces before it are printed, so that it is the same as with -j 1.
  const bool color = use_color(o.color, io.err_is_tty, io);
  const bool streaming = std::min<std::size_t>(o.jobs, traces.size()) <= 1;
  std::vector<Result> results(traces.size());
  auto run_one = [&](std::size_t index) {
    Result& res = results[index];
    eval::ScoreWriter writer(o.shown, traces[index], many, csv_columns, res.out);
    TimelineListener plotter(writer, timeline);
    TraceRunOptions ro;
    ro.max_gap = eo.max_gap;
    ro.color = color;
    if (streaming) {
      ro.flush = [&] {
        io.out.write(res.out.data(), static_cast<std::streamsize>(res.out.size()));
        res.out.clear();
        return static_cast<bool>(io.out);
      };
    }
    recognize::Engine engine(*session_of[index]->task, *session_of[index]->model, eo);
    TraceListener& listener = o.plot.empty() ? static_cast<TraceListener&>(writer) : plotter;
    res.code = run_trace(engine, traces[index], ro, listener, res.err);
  };
  int code = kExitOk;
  auto print = [&](std::size_t index) {
    Result& res = results[index];
    io.out.write(res.out.data(), static_cast<std::streamsize>(res.out.size()));
    io.err_raw(color) << res.err;  // rendered diagnostics, safe already
    code = std::max(code, res.code);
    res.out = fmt::memory_buffer();
    return static_cast<bool>(io.out);  // a broken pipe: start no further trace
  };
  eval::run_ordered(traces.size(), o.jobs, run_one, print);
  if (!io.out) return code;  // broken pipe: stop quietly
  io.out.flush();
  if (!o.plot.empty() && code == kExitOk) {
    const std::string& path = traces.front();
    timeline.title =
        fmt::format("{} ({})", path == "-" ? "<stdin>" : path, o.recognizer.recognizer);
    if (auto e = write_file_atomically(o.plot, eval::timeline_svg(timeline)); !e.empty())
      return input_error(io, e);
  }
  return code;
}

}  // namespace

void setup_score(CLI::App& app, RunState& state) {
  auto o = std::make_shared<ScoreOptions>();
  auto* sub = add_task_subcommand(app, "score",
                                  "Rank the feasible actions for every sample of recorded traces",
                                  o->paths, WorldFrom::kArgumentOrTraceHeaders);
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
  finish_subcommand(
      sub, state,
      "Example:\n"
      "  mdesc score domains/kitchen.pddl examples/kitchen/kitchen.world.json \\\n"
      "      examples/kitchen/pick-sponge.trace.ndjson --summary\n"
      "\n"
      "Each sample's line echoes its t. A trace's 'commit' lines, and 'grasp'/'release' events\n"
      "(which commit the last action recognized from motion that they can end), apply the\n"
      "action's effects and restart the belief\n"
      "over the new feasible set. --plot draws what eval --plot draws for one trace: every\n"
      "feasible action's probability, commits as dashed lines, labelled segments shaded.\n"
      "Exit status: 0 success, 2 usage or input error.",
      o->output, "the scores", [o](Io& io) { return run_score(*o, io); });
}

}  // namespace mdesc::cli
