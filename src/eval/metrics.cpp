#include "mdesc/eval/metrics.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <set>

namespace mdesc::eval {

bool top1_correct(const ScoredSample& s) {
  return s.label && s.top && *s.top == *s.label && s.top_strict && s.evidence_backed;
}

std::size_t calibration_bin(double confidence) {
  if (!(confidence > 0)) return 0;  // also NaN
  const double scaled = std::floor(confidence * static_cast<double>(kCalibrationBins));
  return std::min(kCalibrationBins - 1, static_cast<std::size_t>(std::min(scaled, 1e9)));
}

double expected_calibration_error(const CalibrationBin (&bins)[kCalibrationBins]) {
  std::uint64_t n = 0;
  double gap = 0;
  for (const auto& b : bins) {
    n += b.count;
    gap += std::abs(static_cast<double>(b.correct) - b.sum_confidence);
  }
  return n ? gap / static_cast<double>(n) : 0.0;
}

void Metrics::merge(const Metrics& o) {
  samples += o.samples;
  top1_correct += o.top1_correct;
  top_tied += o.top_tied;
  top_unbacked += o.top_unbacked;
  intention_correct += o.intention_correct;
  uncertain += o.uncertain;
  sum_p_truth += o.sum_p_truth;
  sum_log_loss += o.sum_log_loss;
  sum_brier += o.sum_brier;
  segments += o.segments;
  for (std::size_t k = 0; k < kCheckpointCount; ++k)
    checkpoint_correct[k] += o.checkpoint_correct[k];
  time_to_first.insert(time_to_first.end(), o.time_to_first.begin(), o.time_to_first.end());
  time_to_stable.insert(time_to_stable.end(), o.time_to_stable.begin(), o.time_to_stable.end());
  for (const auto& [truth, row] : o.confusion)
    for (const auto& [pred, n] : row) confusion[truth][pred] += n;
  null_samples += o.null_samples;
  null_uncertain += o.null_uncertain;
  commits += o.commits;
  commits_recognized += o.commits_recognized;
  for (std::size_t b = 0; b < kCalibrationBins; ++b) {
    calibration[b].count += o.calibration[b].count;
    calibration[b].sum_confidence += o.calibration[b].sum_confidence;
    calibration[b].correct += o.calibration[b].correct;
  }
}

namespace {

double ratio(double a, double b) { return b > 0 ? a / b : 0.0; }

std::optional<double> median_reached(std::vector<double> v) {
  v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return x < 0; }), v.end());
  if (v.empty()) return std::nullopt;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double reached_rate(const std::vector<double>& v) {
  if (v.empty()) return 0;
  auto n = std::count_if(v.begin(), v.end(), [](double x) { return x >= 0; });
  return static_cast<double>(n) / static_cast<double>(v.size());
}

}  // namespace

Summary summarize(const Metrics& m) {
  Summary s;
  const auto n = static_cast<double>(m.samples);
  s.top1_accuracy = ratio(static_cast<double>(m.top1_correct), n);
  s.intention_accuracy = ratio(static_cast<double>(m.intention_correct), n);
  s.uncertain_rate = ratio(static_cast<double>(m.uncertain), n);
  s.mean_p_truth = ratio(m.sum_p_truth, n);
  s.log_loss = ratio(m.sum_log_loss, n);
  s.brier = ratio(m.sum_brier, n);
  s.ece = expected_calibration_error(m.calibration);
  s.recognized_at_commit =
      ratio(static_cast<double>(m.commits_recognized), static_cast<double>(m.commits));
  for (std::size_t k = 0; k < kCheckpointCount; ++k)
    s.checkpoint_accuracy[k] =
        ratio(static_cast<double>(m.checkpoint_correct[k]), static_cast<double>(m.segments));
  s.median_time_to_first = median_reached(m.time_to_first);
  s.median_time_to_stable = median_reached(m.time_to_stable);
  s.reached_first_rate = reached_rate(m.time_to_first);
  s.reached_stable_rate = reached_rate(m.time_to_stable);

  // Precision and recall per action, from the confusion matrix of intentions.
  std::set<std::string> actions;
  std::map<std::string, std::uint64_t> predicted;  // column sums
  for (const auto& [truth, row] : m.confusion) {
    actions.insert(truth);
    for (const auto& [pred, c] : row) {
      predicted[pred] += c;
      if (pred != "uncertain") actions.insert(pred);
    }
  }
  for (const auto& a : actions) {
    Summary::PerAction pa;
    pa.action = a;
    std::uint64_t tp = 0;
    if (auto it = m.confusion.find(a); it != m.confusion.end()) {
      for (const auto& [pred, c] : it->second) pa.support += c;
      if (auto jt = it->second.find(a); jt != it->second.end()) tp = jt->second;
    }
    pa.precision = ratio(static_cast<double>(tp), static_cast<double>(predicted[a]));
    pa.recall = ratio(static_cast<double>(tp), static_cast<double>(pa.support));
    s.per_action.push_back(pa);
  }
  return s;
}

void TraceAccumulator::add(const ScoredSample& s) {
  if (open_ && label_ != s.label) close_segment();
  if (!open_) {
    open_ = true;
    label_ = s.label;
  }
  const bool ok = top1_correct(s);
  segment_.push_back({s.t, ok});
  if (!s.label) {
    ++m_.null_samples;
    if (!s.intention) ++m_.null_uncertain;
    return;
  }
  ++m_.samples;
  if (ok) ++m_.top1_correct;
  if (s.top && !s.top_strict) ++m_.top_tied;
  if (s.top && !s.evidence_backed) ++m_.top_unbacked;
  if (s.top) {
    // Samples with nothing feasible have no top probability to calibrate.
    const double c = std::clamp(std::isfinite(s.confidence) ? s.confidence : 0.0, 0.0, 1.0);
    CalibrationBin& bin = m_.calibration[calibration_bin(c)];
    ++bin.count;
    bin.sum_confidence += c;
    if (ok) ++bin.correct;
  }
  if (s.intention && *s.intention == *s.label) ++m_.intention_correct;
  if (!s.intention) ++m_.uncertain;
  const double p = std::clamp(std::isfinite(s.p_truth) ? s.p_truth : 0.0, 0.0, 1.0);
  m_.sum_p_truth += p;
  m_.sum_log_loss += -std::log(std::max(p, kMinProbability));
  m_.sum_brier += std::isfinite(s.brier) ? std::clamp(s.brier, 0.0, 2.0) : 2.0;
  m_.confusion[*s.label][s.intention ? *s.intention : "uncertain"] += 1;
}

void TraceAccumulator::add_commit(const std::optional<std::string>& committed,
                                  const std::optional<std::string>& recognized) {
  close_segment();
  ++m_.commits;
  if (committed && recognized && *committed == *recognized) ++m_.commits_recognized;
}

void TraceAccumulator::finish() { close_segment(); }

void TraceAccumulator::close_segment() {
  if (open_ && label_ && !segment_.empty()) {
    const double t0 = segment_.front().t;
    const double t1 = segment_.back().t;
    ++m_.segments;
    // Checkpoint k: the last sample at or before t0 + f (t1 - t0).
    std::size_t j = 0;
    for (std::size_t k = 0; k < kCheckpointCount; ++k) {
      const double at = t0 + kCheckpoints[k] * (t1 - t0);
      while (j + 1 < segment_.size() && segment_[j + 1].t <= at + 1e-9) ++j;
      if (segment_[j].top_is_truth) ++m_.checkpoint_correct[k];
    }
    double first = -1, stable = -1;
    for (const auto& p : segment_) {
      if (p.top_is_truth && first < 0) first = p.t - t0;
      if (p.top_is_truth && stable < 0) stable = p.t - t0;
      if (!p.top_is_truth) stable = -1;
    }
    m_.time_to_first.push_back(first);
    m_.time_to_stable.push_back(stable);
  }
  segment_.clear();
  open_ = false;
  label_.reset();
}

std::string percent(double fraction) { return fmt::format("{:.1f}%", 100.0 * fraction); }

}  // namespace mdesc::eval
