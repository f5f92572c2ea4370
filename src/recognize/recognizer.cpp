#include "mdesc/recognize/recognizer.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mdesc::recognize {

std::string_view recognizer_name(RecognizerKind k) {
  switch (k) {
    case RecognizerKind::kArgmax: return "argmax";
    case RecognizerKind::kBayes: return "bayes";
    case RecognizerKind::kMaxent: return "maxent";
  }
  return "?";
}

std::optional<RecognizerKind> parse_recognizer(std::string_view s) {
  for (auto k : {RecognizerKind::kArgmax, RecognizerKind::kBayes, RecognizerKind::kMaxent})
    if (s == recognizer_name(k)) return k;
  return std::nullopt;
}

void normalize_log(std::span<double> x, std::span<double> p) {
  if (x.empty()) return;
  double m = -std::numeric_limits<double>::infinity();
  for (double v : x) m = std::max(m, v);
  if (!std::isfinite(m)) {  // every entry -inf (or none finite): fall back to uniform
    std::fill(x.begin(), x.end(), -std::log(static_cast<double>(x.size())));
    std::fill(p.begin(), p.end(), 1.0 / static_cast<double>(x.size()));
    return;
  }
  // One exp per entry: p_k = e^(x_k - m) / sum, x_k - lse = (x_k - m) - ln(sum).
  double sum = 0;
  for (std::size_t k = 0; k < x.size(); ++k) sum += (p[k] = std::exp(x[k] - m));
  const double inv = 1.0 / sum;
  const double lse = m + std::log(sum);
  for (std::size_t k = 0; k < x.size(); ++k) {
    x[k] -= lse;
    p[k] *= inv;
  }
}

std::optional<std::size_t> Recognizer::top() const {
  if (p_.empty()) return std::nullopt;
  return static_cast<std::size_t>(std::max_element(p_.begin(), p_.end()) - p_.begin());
}

std::optional<std::size_t> Recognizer::intention() const {
  if (p_.size() == 1) return 0;  // the only feasible action: recognized symbolically
  auto t = top();
  if (t && p_[*t] >= params_.threshold) return t;
  return std::nullopt;
}

namespace {

// Shared by argmax and bayes: the likelihood term of one sample. Actions without evidence
// get the mean cost of those with evidence, so a sample says nothing about them either way
// (a zero would favour actions whose descriptors happen to be undefined).
bool fill_costs(const SampleEvidence& e, std::vector<double>& cost) {
  cost.resize(e.actions.size());
  double sum = 0;
  std::size_t n = 0;
  for (const auto& a : e.actions)
    if (a.cost) {
      sum += *a.cost;
      ++n;
    }
  if (n == 0) return false;
  const double mean = sum / static_cast<double>(n);
  for (std::size_t k = 0; k < e.actions.size(); ++k) cost[k] = e.actions[k].cost.value_or(mean);
  return true;
}

/// The paper's recognizer: each sample on its own, the least-cost action wins.
/// Probabilities shown are the sample's softmax(-beta C), which ranks exactly as the costs do.
class ArgmaxRecognizer final : public Recognizer {
 public:
  explicit ArgmaxRecognizer(const RecognizerParams& p) : Recognizer(RecognizerKind::kArgmax, p) {}
  void reset(std::size_t n) override {
    p_.assign(n, n ? 1.0 / static_cast<double>(n) : 0.0);
    log_.assign(n, 0.0);
    has_evidence_ = false;
  }
  void update(const SampleEvidence& e) override {
    has_evidence_ = fill_costs(e, cost_);
    if (!has_evidence_) {
      reset(p_.size());
      return;
    }
    for (std::size_t k = 0; k < cost_.size(); ++k) log_[k] = -params_.beta * cost_[k];
    normalize_log(log_, p_);
  }
  /// The least-cost action whenever the sample had evidence: the paper applies no threshold.
  std::optional<std::size_t> intention() const override {
    if (p_.size() == 1) return 0;
    if (!has_evidence_) return std::nullopt;
    return top();
  }

 private:
  std::vector<double> cost_, log_;
  bool has_evidence_ = false;
};

/// Recursive Bayes with forgetting: L_t = g L_{t-1} - beta C_t, g = exp(-dt/tau).
class BayesRecognizer final : public Recognizer {
 public:
  explicit BayesRecognizer(const RecognizerParams& p) : Recognizer(RecognizerKind::kBayes, p) {}
  void reset(std::size_t n) override {
    log_.assign(n, n ? -std::log(static_cast<double>(n)) : 0.0);
    p_.assign(n, n ? 1.0 / static_cast<double>(n) : 0.0);
  }
  void update(const SampleEvidence& e) override {
    const double g = params_.tau > 0 ? std::exp(-std::max(e.dt, 0.0) / params_.tau) : 0.0;
    const bool evidence = fill_costs(e, cost_);
    for (std::size_t k = 0; k < log_.size(); ++k) {
      log_[k] *= g;  // idle samples only decay toward uniform
      if (evidence) log_[k] -= params_.beta * cost_[k];
    }
    normalize_log(log_, p_);
  }

 private:
  std::vector<double> cost_, log_;
};

/// Max-ent goal prediction (Dragan & Srinivasa; Javdani et al.): the commanded step i is
/// scored by how much it detours from a straight path to each goal:
/// log P(g) += -beta_g (|i| + d(p + i, g) - d(p, g)). Actions without a goal are not updated.
class MaxentRecognizer final : public Recognizer {
 public:
  explicit MaxentRecognizer(const RecognizerParams& p) : Recognizer(RecognizerKind::kMaxent, p) {}
  void reset(std::size_t n) override {
    log_.assign(n, n ? -std::log(static_cast<double>(n)) : 0.0);
    p_.assign(n, n ? 1.0 / static_cast<double>(n) : 0.0);
  }
  void update(const SampleEvidence& e) override {
    if (params_.maxent_tau > 0) {
      const double g = std::exp(-std::max(e.dt, 0.0) / params_.maxent_tau);
      for (double& l : log_) l *= g;
    }
    if (!e.linear_idle) {
      const double step = e.i_W.norm();
      const Eigen::Vector3d next = e.p_WE + e.i_W;
      for (std::size_t k = 0; k < log_.size() && k < e.actions.size(); ++k) {
        const auto& goal = e.actions[k].goal_W;
        if (!goal) continue;
        // Detour of this step from the straight line to g (m), in [0, 2|i|].
        const double detour = step + (next - *goal).norm() - (e.p_WE - *goal).norm();
        if (std::isfinite(detour)) log_[k] -= params_.maxent_beta * std::max(detour, 0.0);
      }
    }
    normalize_log(log_, p_);
    cap();
  }

 private:
  // No goal is ever certain (the baseline caps at 0.99): keeps the belief able to switch.
  void cap() {
    if (p_.size() < 2 || params_.max_probability >= 1.0) return;
    auto t = top();
    if (!t || p_[*t] <= params_.max_probability) return;
    const double rest = 1.0 - p_[*t];
    const double want_rest = 1.0 - params_.max_probability;
    for (std::size_t k = 0; k < p_.size(); ++k) {
      if (k == *t) continue;
      p_[k] = rest > 0 ? p_[k] * want_rest / rest
                       : want_rest / static_cast<double>(p_.size() - 1);
    }
    p_[*t] = params_.max_probability;
    for (std::size_t k = 0; k < p_.size(); ++k) log_[k] = std::log(p_[k]);
  }
  std::vector<double> log_;
};

}  // namespace

std::unique_ptr<Recognizer> make_recognizer(RecognizerKind kind, const RecognizerParams& params) {
  switch (kind) {
    case RecognizerKind::kArgmax: return std::make_unique<ArgmaxRecognizer>(params);
    case RecognizerKind::kBayes: return std::make_unique<BayesRecognizer>(params);
    case RecognizerKind::kMaxent: return std::make_unique<MaxentRecognizer>(params);
  }
  return nullptr;
}

}  // namespace mdesc::recognize
