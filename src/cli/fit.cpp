#include "fit.hpp"

#include <fmt/format.h>

#include <map>
#include <nlohmann/json.hpp>

#include "output_file.hpp"

namespace mdesc::cli {
namespace {

std::string pct(double v) { return fmt::format("{:.1f}%", 100.0 * v); }

nlohmann::ordered_json score_json(const eval::LabelScore& s) {
  return {{"samples", s.samples}, {"top1", s.top1()}, {"log_loss", s.log_loss()}};
}

nlohmann::ordered_json params_json(const eval::FitReport& r) {
  nlohmann::ordered_json params = nlohmann::ordered_json::object();
  recognize::EngineOptions o = r.params;
  for (const auto* p : recognize::fitted_params(r.recognizer))
    params[std::string(p->name)] = p->ref(o);
  return params;
}

}  // namespace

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

  if (auto e = eval::load_fit_traces(fit_traces, o.recognizer.engine.max_gap); !e.empty()) {
    io.err << e;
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
    if (!reports.back().error.empty()) {
      io.err << reports.back().error;
      return kExitInput;
    }
  }
  // The best by the cross-validated objective (on every trace when there is no CV).
  std::size_t best = 0;
  auto judged = [&](const eval::FitReport& r) { return r.folds ? r.cv : r.train; };
  for (std::size_t k = 1; k < reports.size(); ++k)
    if (eval::objective_value(judged(reports[k]), o.objective) <
        eval::objective_value(judged(reports[best]), o.objective))
      best = k;

  const auto& first = reports.front();
  io.out << fmt::format(
      "{} trace{}, {} labelled samples; objective {}; {}\n\n", traces.size(),
      traces.size() == 1 ? "" : "s", first.defaults.samples, eval::objective_name(o.objective),
      first.folds
          ? fmt::format("{}-fold cross-validation by trace", first.folds)
          : std::string("no cross-validation (one trace): figures are on the training trace"));
  io.out << fmt::format("{:<10}  {:>10}  {:>10}  {:>10}  {:>10}  {}\n", "recognizer", "top-1",
                        "log-loss", "CV top-1", "CV loss", "fitted parameters");
  for (std::size_t k = 0; k < reports.size(); ++k) {
    const auto& r = reports[k];
    std::string params;
    recognize::EngineOptions p = r.params;
    for (const auto* spec : recognize::fitted_params(r.recognizer))
      params += fmt::format("{}{}={:.4g}", params.empty() ? "" : " ", spec->name, spec->ref(p));
    const auto& cv = judged(r);
    io.out << fmt::format("{:<10}  {:>10}  {:>10.3f}  {:>10}  {:>10.3f}  {}{}\n",
                          recognize::recognizer_name(r.recognizer), pct(r.defaults.top1()),
                          r.defaults.log_loss(), pct(cv.top1()), cv.log_loss(), params,
                          reports.size() > 1 && k == best ? "  (best)" : "");
  }
  io.out
      << "\ntop-1 and log-loss: the starting (default) parameters on every trace; CV: the fitted\n"
         "parameters on traces their fit did not see. top-1 is evidence-backed: a tie is a miss.\n";

  if (!o.output.empty()) {
    const auto& r = reports[best];
    nlohmann::ordered_json j;
    j["mdesc_params"] = 1;
    j["recognizer"] = std::string(recognize::recognizer_name(r.recognizer));
    j["params"] = params_json(r);
    j["fit"] = {{"objective", std::string(eval::objective_name(o.objective))},
                {"traces", traces.size()},
                {"folds", r.folds},
                {"cross_validated", score_json(r.folds ? r.cv : r.train)},
                {"defaults", score_json(r.defaults)},
                {"training", score_json(r.train)}};
    if (auto e = write_file_atomically(o.output, j.dump(2) + "\n"); !e.empty()) {
      io.err << "mdesc: error: " << e << "\n";
      return kExitInput;
    }
  }
  io.out.flush();
  return io.out ? kExitOk : kExitInput;
}

}  // namespace mdesc::cli
