#include "mdesc/eval/fit.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "mdesc/eval/jobs.hpp"
#include "mdesc/recognize/replay.hpp"

namespace mdesc::eval {
namespace {

constexpr double kMinProbability = 1e-6;  // as eval's log-loss: a zero costs ln(1e6)

/// Scores the labels of one replay.
class LabelScorer final : public recognize::TraceListener {
 public:
  explicit LabelScorer(LabelScore& out) : out_(out) {}
  void on_record(const recognize::Engine& e, const trace::TraceRecord& r) override { label(e, r); }
  void on_sample(const recognize::Engine& e, const trace::TraceRecord& r) override {
    label(e, r);
    if (!truth_ || failed_) return;
    ++out_.samples;
    const auto f = e.feasible_index(*truth_);
    const double p = f ? e.scores()[*f].p : 0.0;
    out_.sum_log_loss += -std::log(std::max(p, kMinProbability));
    // Evidence-backed top-1: a tie at the top, or a belief no evidence moved, is a miss.
    if (f && e.evidence_backed() && e.top_is_strict() && e.top() == f) ++out_.top1_correct;
  }
  bool done() const override { return failed_; }
  bool failed() const { return failed_; }
  const std::string& error() const { return error_; }

 private:
  void label(const recognize::Engine& e, const trace::TraceRecord& r) {
    if (r.label_change == trace::LabelChange::kNone || failed_) return;
    if (r.label_change == trace::LabelChange::kNull) {
      truth_.reset();
      return;
    }
    auto parsed = e.parse_action(r.label);
    if (!parsed.action) {
      error_ = fmt::format(":{}: error: label: {}\n", r.line, parsed.error);
      failed_ = true;
      return;
    }
    truth_ = std::move(*parsed.action);
  }
  LabelScore& out_;
  std::optional<ground::GroundAction> truth_;
  bool failed_ = false;
  std::string error_;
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
    return score.error.empty() ? objective_value(score, options.objective) : INFINITY;
  };
  LabelScore best_score;
  double best = evaluate(x, best_score);
  // Compass search: try a step up and down each coordinate, keep any improvement, halve the
  // step when none helps. Derivative-free, so the same search serves log-loss and top-1.
  double step = std::log(4.0);
  while (step > std::log(1.1) && r.evaluations < options.max_evaluations &&
         best_score.error.empty()) {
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
  if (error.empty()) error = o.error;
}

LabelScore score_labels(const FitTrace& trace, const recognize::EngineOptions& options) {
  LabelScore score;
  recognize::Engine engine(*trace.task, *trace.model, options);
  LabelScorer scorer(score);
  recognize::ReplayOptions ro;
  ro.max_gap = options.max_gap;
  const auto out = trace.recorded ? recognize::replay_records(engine, *trace.recorded, scorer)
                                  : recognize::replay_trace(engine, trace.path, ro, scorer);
  if (out.error)
    score.error = out.error->to_string();
  else if (scorer.failed())
    score.error = (trace.path == "-" ? "<stdin>" : trace.path) + scorer.error();
  return score;
}

std::string load_fit_traces(std::vector<FitTrace>& traces, double max_gap) {
  for (auto& t : traces) {
    auto rec = std::make_shared<recognize::RecordedTrace>();
    if (auto e = recognize::read_trace(t.path, t.model->initial_geometry(), max_gap, *rec))
      return e->to_string();
    t.recorded = std::move(rec);
  }
  return {};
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
  if (!rep.defaults.error.empty()) {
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

}  // namespace mdesc::eval
