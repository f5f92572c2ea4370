#include "fit.hpp"

#include <fmt/format.h>

#include "mdesc/recognize/replay.hpp"
#include "output_file.hpp"
#include "subcommand.hpp"

namespace mdesc::cli {

void setup_fit(CLI::App& app, RunState& state) {
  auto [o, sub] =
      add_task_subcommand<FitCliOptions>(app, "fit", WorldFrom::kArgumentOrTraceHeaders);
  sub->add_option("TRACE", o->inputs, "Labelled traces (*.ndjson, *.csv)")->type_name("NDJSON|CSV");
  add_recognizer_options(sub, o->recognizer, /*allow_all=*/true);
  add_choice<eval::FitObjective>(
      sub, "--objective", o->objective,
      {{"log-loss", eval::FitObjective::kLogLoss}, {"top1", eval::FitObjective::kTop1}},
      "What the fit optimises: log-loss (likelihood of the labels) or top1");
  sub->add_option("--folds", o->folds, "k of the k-fold cross-validation by trace")
      ->check(CLI::Range(2u, 1000u))
      ->default_val(5);
  add_jobs_option(sub, o->jobs, "Replay this many traces at once");
  sub->add_option("-o,--output", o->output, "Write the fitted PARAMS.json here (atomically)");
  add_world_options(sub, o->paths, o->color);
  finish_subcommand(sub, state, [o](Io& io) { return run_fit(*o, io); });
}

int run_fit(FitCliOptions o, Io& io) {
  std::vector<std::string> traces = o.inputs;
  world_may_be_a_trace(o.paths, traces);
  if (traces.empty()) return input_error(io, "fit needs labelled traces after DOMAIN [WORLD]");
  if (std::count(traces.begin(), traces.end(), "-") > 0)
    return input_error(io, "fit reads every trace many times: give files, not standard input");
  if (!resolve_recognizer(o.recognizer, io)) return kExitInput;
  SessionSet sessions = session_set(o.paths, io, o.color);
  std::vector<eval::TraceJob> jobs;
  if (!trace_jobs(sessions, traces, jobs, io)) return kExitInput;
  std::vector<eval::FitTrace> fit_traces;
  for (const eval::TraceJob& j : jobs)
    fit_traces.push_back({&*j.task->task, &*j.task->model, j.path, nullptr});

  const bool color = use_color(o.color, io.err_is_tty, io);
  if (auto e = eval::load_fit_traces(fit_traces, o.recognizer.engine.max_gap)) {
    io.err_raw(color) << recognize::render_replay_error(*e, color);  // safe already
    return kExitInput;
  }

  auto show = [&](std::string_view what, std::size_t done, std::size_t total) {
    draw_progress(io, done, total,
                  fmt::format("fit {}: {}/{} folds", what, std::min(done, total - 1), total - 1));
  };

  eval::FitOptions fo;
  fo.recognizer = o.recognizer.engine.recognizer;
  fo.start = o.recognizer.engine;
  fo.objective = o.objective;
  fo.folds = o.folds;
  fo.jobs = o.jobs;
  const auto reports = eval::fit_each(fit_traces, o.recognizer.recognizer == "all", fo, show);
  if (const auto& e = reports.back().error) {
    io.err_raw(color) << recognize::render_replay_error(*e, color);  // safe already
    return kExitInput;
  }
  io.out << eval::render_fit_table(reports, o.objective, traces.size());

  if (!o.output.empty()) {
    const eval::FitReport& best = reports[eval::best_report(reports, o.objective)];
    const std::string document = eval::fit_params_document(best, o.objective, traces.size());
    if (!write_file(io, o.output, document)) return kExitInput;
  }
  io.out.flush();
  return io.out ? kExitOk : kExitInput;
}

}  // namespace mdesc::cli
