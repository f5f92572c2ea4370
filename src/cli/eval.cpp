// mdesc eval: recognition metrics over labelled traces, side by side for several recognizers
// or parameter combinations, mergeable across runs (docs/evaluation.md). The report's outputs
// are eval/report_output.hpp.

#include <fmt/format.h>

#include <algorithm>
#include <optional>
#include <set>

#include "commands.hpp"
#include "mdesc/eval/metrics.hpp"
#include "mdesc/eval/report_output.hpp"
#include "mdesc/eval/trace_runs.hpp"
#include "output_file.hpp"
#include "session.hpp"
#include "subcommand.hpp"

namespace mdesc::cli {
namespace {

using eval::ReportFormat;

struct EvalOptions {
  SessionPaths paths;
  std::vector<std::string> traces;
  RecognizerCli recognizer;
  /// "NAME=v1,v2,..." (one per --param); every combination is one row.
  std::vector<std::string> params;
  std::optional<double> min_accuracy;
  ReportFormat format = ReportFormat::kText;
  std::string plot;
  /// eval --format json outputs to merge (then DOMAIN, WORLD and TRACE are not read).
  std::vector<std::string> merge;
  unsigned jobs = 1;
  ColorMode color = ColorMode::kAuto;
  std::string output;  ///< -o: the result to this file instead of standard output
};

/// The report on standard output, the --plot files, and the --min-accuracy verdict.
int emit(const EvalOptions& o, const eval::Report& r, const eval::Timeline* timeline, Io& io) {
  io.out << eval::render(r, o.format);
  io.out.flush();
  if (!o.plot.empty()) {
    // Each is written whole or not at all.
    for (const auto& [path, svg] : eval::plot_files(r, timeline, o.plot))
      if (!write_file(io, path, svg)) return kExitInput;
  }
  if (!o.min_accuracy) return kExitOk;
  if (auto below = eval::below_min_accuracy(r, *o.min_accuracy)) {
    io.err << "mdesc: eval: " << *below << '\n';
    return kExitFindings;
  }
  return kExitOk;
}

int run_eval(const EvalOptions& o, Io& io) {
  if (!o.merge.empty()) {
    if (!o.paths.domain.empty())
      return input_error(io, "--merge reads eval JSON outputs; give no DOMAIN, WORLD or TRACE");
    auto merged = eval::merge_report_files(o.merge);
    return merged ? emit(o, *merged, nullptr, io) : input_error(io, merged.error());
  }
  SessionPaths paths = o.paths;
  std::vector<std::string> traces = o.traces;
  world_may_be_a_trace(paths, traces);
  if (paths.domain.empty() || traces.empty())
    return input_error(io,
                       "eval needs DOMAIN WORLD TRACE... (or --merge FILE.json...)\n"
                       "Run 'mdesc eval --help' for more information.");
  if (std::count(traces.begin(), traces.end(), "-") > 1)
    return input_error(io, "standard input ('-') can be read only once");
  const auto axes = eval::parse_axes(o.params);
  if (!axes) return input_error(io, axes.error());
  // A trace given twice would count its samples twice, and its output could not be merged.
  for (std::set<std::string> seen; const auto& t : traces)
    if (!seen.insert(t).second) return input_error(io, fmt::format("trace '{}' is given twice", t));
  SessionSet sessions = session_set(paths, io, o.color);
  std::vector<eval::TraceJob> jobs;
  if (!trace_jobs(sessions, traces, jobs, io)) return kExitInput;
  RecognizerCli recognizer = o.recognizer;
  if (!resolve_recognizer(recognizer, io)) return kExitInput;
  const auto runs = eval::make_runs(recognizer.recognizer, recognizer.engine, *axes);
  if (!runs) return input_error(io, runs.error());

  const bool want_timeline = !o.plot.empty() && traces.size() == 1;
  eval::Timeline timeline;
  eval::EvalRunOptions run;
  run.jobs = o.jobs;
  run.color = use_color(o.color, io.err_is_tty, io);
  if (want_timeline) run.timeline = &timeline;
  // For people watching, and only with enough files to wait for.
  if (traces.size() >= 8)
    run.progress = [&io, total = traces.size()](std::size_t done) {
      draw_progress(io, done, total, fmt::format("{}/{} traces", done, total));
    };
  int code = kExitOk;
  eval::Report report = eval::make_report(*runs);
  report.traces = eval::evaluate_traces(jobs, *runs, run, [&](auto, std::string_view err, int c) {
    io.err_raw(run.color) << err;  // in file order, whatever order they finished in
    code = std::max(code, c);
    return true;
  });
  if (code != kExitOk) return code;
  if (auto totals = report.recompute_totals(); !totals) return input_error(io, totals.error());
  if (want_timeline) timeline.title = fmt::format("{} ({})", traces.front(), runs->front().label());
  return emit(o, report, want_timeline ? &timeline : nullptr, io);
}

}  // namespace

void setup_eval(CLI::App& app, RunState& state) {
  // DOMAIN and WORLD not required: --merge reads eval outputs instead.
  auto [o, sub] = add_task_subcommand<EvalOptions>(app, "eval", WorldFrom::kArgumentOrTraceHeaders,
                                                   /*required=*/false);
  sub->add_option("TRACE", o->traces, "Labelled traces (*.ndjson, *.csv; '-' reads standard input)")
      ->type_name("NDJSON|CSV");
  add_recognizer_options(sub, o->recognizer, /*allow_all=*/true);
  sub->add_option("--param", o->params,
                  "Sweep a parameter: NAME=V1,V2,... (repeatable; one row per combination)")
      ->type_name("NAME=VALUES")
      ->expected(1)
      ->allow_extra_args(false)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  sub->add_option(
         "--min-accuracy", o->min_accuracy,
         "Exit 1 when the (first) recognizer's evidence-backed top-1 accuracy is below this")
      ->check(finite_range(0.0, 1.0));
  add_choice<ReportFormat>(
      sub, "--format", o->format,
      {{"text", ReportFormat::kText}, {"json", ReportFormat::kJson}, {"csv", ReportFormat::kCsv}},
      "Output format: text, json or csv");
  sub->add_option("--plot", o->plot,
                  "Write the confusion matrix to FILE.svg, the reliability diagram to "
                  "FILE-reliability.svg (one trace: also FILE-timeline.svg)")
      ->type_name("SVG");
  sub->add_option("--merge", o->merge, "Merge eval --format json outputs instead of reading traces")
      ->type_name("JSON")
      ->take_all();
  add_jobs_option(sub, o->jobs, "Evaluate this many traces at once (results do not depend on it)");
  add_world_options(sub, o->paths, o->color);
  finish_subcommand(sub, state, o->output, "the report", [o](Io& io) { return run_eval(*o, io); });
}

}  // namespace mdesc::cli
