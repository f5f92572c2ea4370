#include "mdesc/eval/fit.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "mdesc/eval/jobs.hpp"
#include "mdesc/eval/labels.hpp"
#include "mdesc/eval/metrics.hpp"
#include "mdesc/recognize/replay.hpp"

namespace mdesc::eval {
namespace {

constexpr double kMinProbability = 1e-6;  // as eval's log-loss: a zero costs ln(1e6)

/// Scores the labels of one replay.
class LabelScorer final : public recognize::TraceListener {
 public:
  explicit LabelScorer(LabelScore& out) : out_(out) {}
  void on_record(const recognize::Engine& e, const trace::TraceRecord& r) override {
    labels_.update(e, r);
  }
  void on_sample(const recognize::Engine& e, const trace::TraceRecord& r) override {
    labels_.update(e, r);
    const auto& truth = labels_.truth();
    if (!truth) return;
    ++out_.samples;
    const auto f = e.feasible_index(*truth);
    const double p = f ? e.scores()[*f].p : 0.0;
    out_.sum_log_loss += -std::log(std::max(p, kMinProbability));
    // Evidence-backed top-1: a tie at the top, or a belief no evidence moved, is a miss.
    if (f && e.evidence_backed() && e.top_is_strict() && e.top() == f) ++out_.top1_correct;
  }
  bool done() const override { return labels_.failure().has_value(); }
  /// A label that names no action (MD0703): the replay stops there, and locates it.
  std::optional<recognize::RecordError> failure() const override { return labels_.failure(); }

 private:
  LabelScore& out_;
  LabelTracker labels_;
};

/// Where the search moves a parameter: log(v + offset), so that parameters whose natural
/// value is 0 (one sample of look-ahead) can be reached and left.
struct Axis {
  const recognize::ParamSpec* spec;
  double offset;
  double to_x(double v) const { return std::log(v + offset); }
  double to_v(double x) const { return std::clamp(std::exp(x) - offset, 0.0, 1e5); }
};

// recognize::fitted_params gives only parameters with a fit_offset.
Axis axis_of(const recognize::ParamSpec* p) { return {p, *p->fit_offset}; }

LabelScore score_all(const std::vector<FitTrace>& traces, const std::vector<std::size_t>& which,
                     const recognize::EngineOptions& o, unsigned jobs) {
  std::vector<LabelScore> parts(which.size());
  run_ordered(which.size(), jobs,
              [&](std::size_t k) { parts[k] = score_labels(traces[which[k]], o); });
  // Summed in trace order whatever the threads did: the same bits for every -j.
  LabelScore total;
  for (const auto& p : parts) total.add(p);
  return total;
}

FitResult fit_on(const std::vector<FitTrace>& traces, const std::vector<std::size_t>& which,
                 const FitOptions& options) {
  FitResult r;
  recognize::EngineOptions o = options.start;
  o.recognizer = options.recognizer;
  std::vector<Axis> axes;
  for (const auto* p : recognize::fitted_params(options.recognizer)) axes.push_back(axis_of(p));
  std::vector<double> x;
  for (const auto& a : axes) x.push_back(a.to_x(a.spec->ref(o)));
  auto at = [&](const std::vector<double>& point) {
    recognize::EngineOptions c = o;
    for (std::size_t k = 0; k < axes.size(); ++k) {
      double v = axes[k].to_v(point[k]);
      if (!axes[k].spec->accepts(v)) v = axes[k].spec->ref(o);  // e.g. tau 0: keep the start
      axes[k].spec->ref(c) = v;
    }
    return c;
  };
  auto evaluate = [&](const std::vector<double>& point, LabelScore& score) {
    ++r.evaluations;
    score = score_all(traces, which, at(point), options.jobs);
    return !score.error ? objective_value(score, options.objective) : INFINITY;
  };
  LabelScore best_score;
  double best = evaluate(x, best_score);
  // Compass search: try a step up and down each coordinate, keep any improvement, halve the
  // step when none helps. Derivative-free, so the same search serves log-loss and top-1.
  double step = std::log(4.0);
  while (step > std::log(1.1) && r.evaluations < options.max_evaluations && !best_score.error) {
    bool improved = false;
    for (std::size_t k = 0; k < axes.size() && r.evaluations < options.max_evaluations; ++k) {
      for (const double dir : {+1.0, -1.0}) {
        std::vector<double> y = x;
        y[k] += dir * step;
        LabelScore s;
        const double f = evaluate(y, s);
        if (f < best - 1e-12) {
          best = f;
          best_score = s;
          x = std::move(y);
          improved = true;
          break;
        }
      }
    }
    if (!improved) step /= 2;
  }
  r.params = at(x);
  r.train = best_score;
  return r;
}

}  // namespace

void LabelScore::add(const LabelScore& o) {
  samples += o.samples;
  top1_correct += o.top1_correct;
  sum_log_loss += o.sum_log_loss;
  if (!error) error = o.error;
}

LabelScore score_labels(const FitTrace& trace, const recognize::EngineOptions& options) {
  LabelScore score;
  recognize::Engine engine(*trace.task, *trace.model, options);
  LabelScorer scorer(score);
  recognize::ReplayOptions ro;
  ro.max_gap = options.max_gap;
  const auto out = trace.recorded ? recognize::replay_records(engine, *trace.recorded, scorer)
                                  : recognize::replay_trace(engine, trace.path, ro, scorer);
  score.error = out.error;
  return score;
}

std::optional<recognize::ReplayError> load_fit_traces(std::vector<FitTrace>& traces,
                                                      double max_gap) {
  for (auto& t : traces) {
    auto rec = std::make_shared<recognize::RecordedTrace>();
    if (auto e = recognize::read_trace(t.path, t.model->initial_geometry(), max_gap, *rec))
      return e;
    t.recorded = std::move(rec);
  }
  return std::nullopt;
}

std::string_view objective_name(FitObjective o) {
  return o == FitObjective::kTop1 ? "top1" : "log-loss";
}

double objective_value(const LabelScore& score, FitObjective objective) {
  if (objective == FitObjective::kTop1)
    return -score.top1() + 1e-3 * score.log_loss();  // log-loss breaks ties
  return score.log_loss();
}

unsigned fold_of(std::size_t index, unsigned folds) {
  return folds ? static_cast<unsigned>(index % folds) : 0;
}

unsigned effective_folds(std::size_t count, unsigned folds) {
  if (count < 2) return 0;
  return static_cast<unsigned>(std::min<std::size_t>(folds, count));
}

std::vector<CvSplit> cv_splits(std::size_t count, unsigned folds) {
  const unsigned k = effective_folds(count, folds);
  std::vector<CvSplit> splits(k);
  for (std::size_t i = 0; i < count && k; ++i)
    for (unsigned f = 0; f < k; ++f)
      (fold_of(i, k) == f ? splits[f].test : splits[f].train).push_back(i);
  return splits;
}

FitResult fit_params(const std::vector<FitTrace>& traces, const FitOptions& options) {
  std::vector<std::size_t> all(traces.size());
  for (std::size_t k = 0; k < all.size(); ++k) all[k] = k;
  return fit_on(traces, all, options);
}

FitReport fit(const std::vector<FitTrace>& traces, const FitOptions& options,
              const FitProgress& progress) {
  FitReport rep;
  rep.recognizer = options.recognizer;
  rep.folds = effective_folds(traces.size(), options.folds);
  std::vector<std::size_t> all(traces.size());
  for (std::size_t k = 0; k < all.size(); ++k) all[k] = k;
  const std::string what(recognize::recognizer_name(options.recognizer));
  const std::size_t steps = rep.folds + 1;
  if (progress) progress(what, 0, steps);
  recognize::EngineOptions start = options.start;
  start.recognizer = options.recognizer;
  rep.defaults = score_all(traces, all, start, options.jobs);
  if (rep.defaults.error) {
    rep.error = rep.defaults.error;
    return rep;
  }
  const std::vector<CvSplit> splits = cv_splits(traces.size(), options.folds);
  for (std::size_t f = 0; f < splits.size(); ++f) {
    const FitResult fr = fit_on(traces, splits[f].train, options);
    rep.evaluations += fr.evaluations;
    rep.cv.add(score_all(traces, splits[f].test, fr.params, options.jobs));
    if (progress) progress(what, f + 1, steps);
  }
  const FitResult final_fit = fit_on(traces, all, options);
  rep.evaluations += final_fit.evaluations;
  rep.params = final_fit.params;
  rep.train = final_fit.train;
  if (progress) progress(what, steps, steps);
  return rep;
}

const LabelScore& judged_score(const FitReport& report) {
  return report.folds ? report.cv : report.train;
}

std::size_t best_report(const std::vector<FitReport>& reports, FitObjective objective) {
  std::size_t best = 0;
  for (std::size_t k = 1; k < reports.size(); ++k)
    if (objective_value(judged_score(reports[k]), objective) <
        objective_value(judged_score(reports[best]), objective))
      best = k;
  return best;
}

namespace {

nlohmann::ordered_json score_json(const LabelScore& s) {
  return {{"samples", s.samples}, {"top1", s.top1()}, {"log_loss", s.log_loss()}};
}

}  // namespace

std::string render_fit_table(const std::vector<FitReport>& reports, FitObjective objective,
                             std::size_t trace_count) {
  if (reports.empty()) return {};
  const FitReport& first = reports.front();
  std::string out = fmt::format(
      "{} trace{}, {} labelled samples; objective {}; {}\n\n", trace_count,
      trace_count == 1 ? "" : "s", first.defaults.samples, objective_name(objective),
      first.folds
          ? fmt::format("{}-fold cross-validation by trace", first.folds)
          : std::string("no cross-validation (one trace): figures are on the training trace"));
  out += fmt::format("{:<10}  {:>10}  {:>10}  {:>10}  {:>10}  {}\n", "recognizer", "top-1",
                     "log-loss", "CV top-1", "CV loss", "fitted parameters");
  const std::size_t best = best_report(reports, objective);
  for (std::size_t k = 0; k < reports.size(); ++k) {
    const FitReport& r = reports[k];
    std::string params;
    recognize::EngineOptions p = r.params;
    for (const auto* spec : recognize::fitted_params(r.recognizer))
      params += fmt::format("{}{}={:.4g}", params.empty() ? "" : " ", spec->name, spec->ref(p));
    const LabelScore& cv = judged_score(r);
    out += fmt::format("{:<10}  {:>10}  {:>10.3f}  {:>10}  {:>10.3f}  {}{}\n",
                       recognize::recognizer_name(r.recognizer), percent(r.defaults.top1()),
                       r.defaults.log_loss(), percent(cv.top1()), cv.log_loss(), params,
                       reports.size() > 1 && k == best ? "  (best)" : "");
  }
  out +=
      "\ntop-1 and log-loss: the starting (default) parameters on every trace; CV: the fitted\n"
      "parameters on traces their fit did not see. top-1 is evidence-backed: a tie is a miss.\n";
  return out;
}

std::string fit_params_document(const FitReport& report, FitObjective objective,
                                std::size_t trace_count) {
  nlohmann::ordered_json params = nlohmann::ordered_json::object();
  recognize::EngineOptions o = report.params;
  for (const auto* p : recognize::fitted_params(report.recognizer))
    params[std::string(p->name)] = p->ref(o);
  nlohmann::ordered_json j;
  j["mdesc_params"] = 1;
  j["recognizer"] = std::string(recognize::recognizer_name(report.recognizer));
  j["params"] = std::move(params);
  j["fit"] = {{"objective", std::string(objective_name(objective))},
              {"traces", trace_count},
              {"folds", report.folds},
              {"cross_validated", score_json(judged_score(report))},
              {"defaults", score_json(report.defaults)},
              {"training", score_json(report.train)}};
  return j.dump(2) + "\n";
}

std::vector<FitReport> fit_each(const std::vector<FitTrace>& traces, bool every_recognizer,
                                FitOptions options, const FitProgress& progress) {
  std::vector<recognize::RecognizerKind> kinds{options.recognizer};
  if (every_recognizer)
    kinds.assign(std::begin(recognize::kAllRecognizers), std::end(recognize::kAllRecognizers));
  std::vector<FitReport> reports;
  for (const recognize::RecognizerKind kind : kinds) {
    options.recognizer = kind;
    reports.push_back(fit(traces, options, progress));
    if (reports.back().error) break;
  }
  return reports;
}

}  // namespace mdesc::eval
