#include "fit.hpp"

#include <fmt/format.h>

#include "output_file.hpp"
#include "trace_runner.hpp"

namespace mdesc::cli {

void setup_fit(CLI::App& app, RunState& state) {
  auto o = std::make_shared<FitCliOptions>();
  auto* sub = app.add_subcommand(
      "fit", "Fit a recognizer's parameters to labelled traces (cross-validated)");
  add_task_arguments(sub, o->paths, WorldFrom::kArgumentOrTraceHeaders);
  sub->add_option("TRACE", o->inputs, "Labelled traces (*.ndjson, *.csv)")->type_name("NDJSON|CSV");
  add_recognizer_options(sub, o->recognizer, /*allow_all=*/true);
  add_choice<eval::FitObjective>(
      sub, "--objective", o->objective,
      {{"log-loss", eval::FitObjective::kLogLoss}, {"top1", eval::FitObjective::kTop1}},
      "What the fit optimises: log-loss (likelihood of the labels) or top1");
  sub->add_option("--folds", o->folds, "k of the k-fold cross-validation by trace")
      ->check(CLI::Range(2u, 1000u))
      ->default_val(5);
  sub->add_option("-j,--jobs", o->jobs, "Replay this many traces at once")
      ->check(CLI::Range(1u, 256u))
      ->default_val(1);
  sub->add_option("-o,--output", o->output, "Write the fitted PARAMS.json here (atomically)");
  add_world_options(sub, o->paths, o->color);
  sub->footer(
      "Example:\n"
      "  mdesc fit domains/kitchen.pddl examples/kitchen/kitchen.world.json \\\n"
      "      examples/kitchen/study/*.trace.ndjson --recognizer all -o fitted.json\n"
      "  mdesc score domains/kitchen.pddl examples/kitchen/kitchen.world.json run.trace.ndjson \\\n"
      "      --params fitted.json\n"
      "\n"
      "The fit maximises the likelihood of the labels (or top-1 with --objective top1) by a\n"
      "pattern search from the current values (--params and the recognizer options set the "
      "start).\n"
      "Each fold's fit is scored on that fold's traces only; the report compares those held-out\n"
      "figures with the defaults'. --recognizer all fits every recognizer and keeps the best by\n"
      "the cross-validated objective. Exit status: 0 success, 2 usage or input error.");
  sub->final_callback([o, &state] { state.exit_code = run_fit(*o, state.io); });
}

int run_fit(FitCliOptions o, Io& io) {
  std::vector<std::string> traces = o.inputs;
  world_may_be_a_trace(o.paths, traces);
  if (traces.empty()) {
    io.err << "mdesc: error: fit needs labelled traces after DOMAIN [WORLD]\n";
    return kExitInput;
  }
  if (std::count(traces.begin(), traces.end(), "-") > 0) {
    io.err << "mdesc: error: fit reads every trace many times: give files, not standard input\n";
    return kExitInput;
  }
  if (!resolve_recognizer(o.recognizer, io)) return kExitInput;
  SessionSet sessions(o.paths, io, o.color);
  std::vector<eval::FitTrace> fit_traces;
  for (const auto& t : traces) {
    Session* s = sessions.for_trace(t);
    if (!s) return kExitInput;
    fit_traces.push_back({&*s->task, &*s->model, t, nullptr});
  }

  const bool color = use_color(o.color, io.err_is_tty, io);
  if (auto e = eval::load_fit_traces(fit_traces, o.recognizer.engine.max_gap)) {
    io.err_raw(color) << render_replay_error(*e, color);  // safe already
    return kExitInput;
  }
  std::vector<recognize::RecognizerKind> kinds;
  if (o.recognizer.recognizer == "all")
    kinds.assign(std::begin(recognize::kAllRecognizers), std::end(recognize::kAllRecognizers));
  else
    kinds.push_back(o.recognizer.engine.recognizer);

  const bool progress = io.err_is_tty;
  auto show = [&](std::string_view what, std::size_t done, std::size_t total) {
    if (!progress) return;
    constexpr std::size_t kWidth = 30;
    const std::size_t filled = total ? done * kWidth / total : kWidth;
    // A progress bar is mdesc's own terminal control: unfiltered (numbers and fixed words only).
    io.err_raw() << fmt::format("\r[{}{}] fit {}: {}/{} folds", std::string(filled, '#'),
                                std::string(kWidth - filled, '.'), what, std::min(done, total - 1),
                                total - 1)
                 << (done == total ? "\r\033[K" : "") << std::flush;
  };

  std::vector<eval::FitReport> reports;
  for (auto kind : kinds) {
    eval::FitOptions fo;
    fo.recognizer = kind;
    fo.start = o.recognizer.engine;
    fo.objective = o.objective;
    fo.folds = o.folds;
    fo.jobs = o.jobs;
    reports.push_back(eval::fit(fit_traces, fo, show));
    if (const auto& e = reports.back().error) {
      io.err_raw(color) << render_replay_error(*e, color);  // safe already
      return kExitInput;
    }
  }
  io.out << eval::render_fit_table(reports, o.objective, traces.size());

  if (!o.output.empty()) {
    const eval::FitReport& best = reports[eval::best_report(reports, o.objective)];
    const std::string document = eval::fit_params_document(best, o.objective, traces.size());
    if (auto e = write_file_atomically(o.output, document); !e.empty()) {
      io.err << "mdesc: error: " << e << "\n";
      return kExitInput;
    }
  }
  io.out.flush();
  return io.out ? kExitOk : kExitInput;
}

}  // namespace mdesc::cli
