#include "mdesc/recognize/recognizer.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "mdesc/source/enum_names.hpp"

namespace mdesc::recognize {

namespace {
// In the order of RecognizerKind.
constexpr auto kRecognizerNames =
    source::enum_names<RecognizerKind>({"argmax", "bayes", "maxent", "fused"}, "?");
}  // namespace

std::string_view recognizer_name(RecognizerKind k) { return kRecognizerNames.name_of(k); }

std::optional<RecognizerKind> parse_recognizer(std::string_view s) {
  return kRecognizerNames.parse(s);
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

// The uniform belief over n actions: P = 1/n, log P = -ln n (both empty when n is 0).
void reset_uniform(std::size_t n, std::vector<double>& log, std::vector<double>& p) {
  log.assign(n, n ? -std::log(static_cast<double>(n)) : 0.0);
  p.assign(n, n ? 1.0 / static_cast<double>(n) : 0.0);
}

// The commanded step over the look-ahead: i = v H (m), or one sample's v dt when H is 0.
Eigen::Vector3d step_W(const SampleEvidence& e, double horizon) {
  return e.v_WE * (horizon > 0 ? horizon : e.dt);
}

// Detour of the step i from the straight line to g (m), in [0, 2|i|]: how much longer the path
// p -> p+i -> g is than p -> g. nullopt when not finite.
std::optional<double> detour(const SampleEvidence& e, const Eigen::Vector3d& i_W,
                             const Eigen::Vector3d& g_W) {
  const double d = i_W.norm() + (e.p_WE + i_W - g_W).norm() - (e.p_WE - g_W).norm();
  if (!std::isfinite(d)) return std::nullopt;
  return std::max(d, 0.0);
}

/// argmax and bayes: a softmax of -beta C over the feasible actions, C the sample's costs.
/// argmax is the paper's recognizer: the least-cost action of the latest evidence-carrying
/// sample wins, and the probabilities shown are that sample's softmax(-beta C), which ranks
/// exactly as the costs do. bayes is recursive Bayes with forgetting in moving time:
/// L_t = g L_{t-1} - beta C_t, g = exp(-dt/tau) with dt the sample's moving time (argmax is
/// the case without memory, but keeps its own arithmetic: its figures are the paper's).
class CostRecognizer final : public Recognizer {
 public:
  CostRecognizer(RecognizerKind kind, const RecognizerParams& p) : Recognizer(kind, p) {}
  void reset(std::size_t n) override { reset_uniform(n, log_, p_); }
  void update(const SampleEvidence& e) override {
    if (!fill_costs(e, cost_)) return;
    if (kind_ == RecognizerKind::kArgmax) {
      for (std::size_t k = 0; k < cost_.size(); ++k) log_[k] = -params_.beta * cost_[k];
    } else {
      const double g = params_.tau > 0 ? std::exp(-e.dt / params_.tau) : 0.0;
      for (std::size_t k = 0; k < log_.size(); ++k) log_[k] = g * log_[k] - params_.beta * cost_[k];
    }
    normalize_log(log_, p_);
  }
  /// argmax: the least-cost action, as the paper applies no threshold.
  std::optional<std::size_t> intention() const override {
    if (kind_ != RecognizerKind::kArgmax) return Recognizer::intention();
    if (p_.size() == 1) return 0;
    return top();
  }

 private:
  std::vector<double> cost_, log_;
};

/// Max-ent goal prediction (Dragan & Srinivasa; Javdani et al.): the commanded step i is
/// scored by how much it detours from a straight path to each goal:
/// log P(g) += -beta_g (|i| + d(p + i, g) - d(p, g)), i = v H (or v dt). Actions without a goal
/// are not updated.
class MaxentRecognizer final : public Recognizer {
 public:
  explicit MaxentRecognizer(const RecognizerParams& p) : Recognizer(RecognizerKind::kMaxent, p) {}
  void reset(std::size_t n) override { reset_uniform(n, log_, p_); }
  void update(const SampleEvidence& e) override {
    if (e.linear_idle) return;  // angular input says nothing about a goal point
    if (params_.maxent_tau > 0) {
      const double g = std::exp(-e.dt / params_.maxent_tau);
      for (double& l : log_) l *= g;
    }
    const Eigen::Vector3d i_W = step_W(e, params_.horizon);
    for (std::size_t k = 0; k < log_.size() && k < e.actions.size(); ++k) {
      const auto& goal = e.actions[k].goal_W;
      if (!goal) continue;
      if (auto d = detour(e, i_W, *goal)) log_[k] -= params_.maxent_beta * *d;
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
    // The others' mass summed, not 1 - p_top: that difference loses every digit when the top
    // is within an ulp of 1.
    double rest = 0;
    for (std::size_t k = 0; k < p_.size(); ++k)
      if (k != *t) rest += p_[k];
    const double want_rest = 1.0 - params_.max_probability;
    for (std::size_t k = 0; k < p_.size(); ++k) {
      if (k == *t) continue;
      p_[k] = rest > 0 ? p_[k] * want_rest / rest : want_rest / static_cast<double>(p_.size() - 1);
    }
    p_[*t] = params_.max_probability;
    for (std::size_t k = 0; k < p_.size(); ++k) log_[k] = std::log(p_[k]);
  }
  std::vector<double> log_;
};

/// The default (docs/recognition.md, "fused"): a hidden Markov model over the feasible actions,
/// filtered forward on evidence only. Each evidence-carrying sample of moving time dt:
///   predict: P(a) <- (1 - h) P(a) + h / N,  h = 1 - exp(-dt / switch_time)
///   update:  log P(a) += -beta_f (dt / 10 ms) C(a) - beta_g,f (dt / H) detour_H(a)
///   report:  (1 - floor) P(a) + floor / N
/// with C the descriptor cost (angles) and detour_H the max-ent path term of the step v H
/// projected toward the action's goal. Both terms are rates per second of motion, so a trace
/// sampled at 50 Hz says as much per second as one at 100 Hz.
class FusedRecognizer final : public Recognizer {
 public:
  explicit FusedRecognizer(const RecognizerParams& p) : Recognizer(RecognizerKind::kFused, p) {}
  void reset(std::size_t n) override {
    reset_uniform(n, log_, p_);
    q_ = p_;
  }
  void update(const SampleEvidence& e) override {
    const std::size_t n = log_.size();
    if (n == 0) return;
    if (!gather(e)) return;
    const double w_cost = params_.fused_beta * e.dt / 0.01;
    const double w_path = params_.fused_beta_g * e.dt / std::max(params_.fused_horizon, e.dt);
    // The sample's log-likelihood per action, shifted so that its best is 0. Actions without
    // a cost, a goal or a detour get the mean of those with one (no evidence either way).
    double best = -std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < n; ++k) {
      double l = 0;
      if (costs_) {
        double c = has_cost_[k] ? cost_[k] : cost_mean_;
        // lambda d/(d + d0): the nearer target is the likelier one, other things equal (the
        // paper weighs direction-of by distance for the same reason).
        if (proximity_) c += prox_[k] >= 0 ? prox_[k] : prox_mean_;
        cost_[k] = c;
        l -= w_cost * c;
      }
      if (path_) {
        if (detour_[k] < 0) detour_[k] = detour_mean_;
        l -= w_path * detour_[k];
      }
      log_[k] = l;
      best = std::max(best, l);
    }
    const bool costs = costs_, path = path_;
    // Predict and update in probability space: one exp per action, no log. The switching
    // floor h/N keeps every prior positive, so the sum cannot vanish.
    const double h = params_.switch_time > 0 ? -std::expm1(-e.dt / params_.switch_time) : 0.0;
    const double floor = h / static_cast<double>(n);
    double sum = 0;
    for (std::size_t k = 0; k < n; ++k)
      sum += (log_[k] = ((1.0 - h) * q_[k] + floor) * std::exp(log_[k] - best));
    if (sum > 0 && std::isfinite(sum)) {
      const double inv = 1.0 / sum;
      for (std::size_t k = 0; k < n; ++k) q_[k] = log_[k] * inv;
    } else {
      // h = 0 and every action the evidence favours already at 0 (the belief underflowed):
      // the sample's own evidence is all that is left to go on.
      for (std::size_t k = 0; k < n; ++k) {
        double l = 0;
        if (costs) l -= w_cost * cost_[k];
        if (path) l -= w_path * detour_[k];
        log_[k] = l;
      }
      normalize_log(log_, q_);
    }
    // What is reported keeps a floor of `fused_floor / N` for every action: evidence that
    // points the wrong way for long (a wrong commit, an operator who changes their mind) is
    // then never certain. The ranking is the filter's.
    const double eps = std::clamp(params_.fused_floor, 0.0, 1.0);
    for (std::size_t k = 0; k < n; ++k) p_[k] = (1.0 - eps) * q_[k] + eps / static_cast<double>(n);
  }

 private:
  // One pass over the evidence: each action's cost, proximity term lambda d/(d + d0) and
  // detour, and the sums of their means; false when the sample moves nothing. The operations
  // are those of one pass per term, in the same order, so the sums are the same bits.
  bool gather(const SampleEvidence& e) {
    const std::size_t m = e.actions.size();
    cost_.resize(m);
    has_cost_.resize(m);
    prox_.resize(m);
    detour_.resize(m);
    const bool want_prox = params_.fused_lambda > 0;
    const bool want_path = !e.linear_idle && params_.fused_beta_g > 0;
    const Eigen::Vector3d i_W = step_W(e, params_.fused_horizon);
    const double step = i_W.norm();                // m
    const Eigen::Vector3d ahead_W = e.p_WE + i_W;  // m
    double cost_sum = 0, prox_sum = 0, detour_sum = 0;
    std::size_t with_cost = 0, with_prox = 0, with_detour = 0;
    for (std::size_t k = 0; k < m; ++k) {
      const ActionEvidence& a = e.actions[k];
      has_cost_[k] = a.cost.has_value();
      if (a.cost) {
        cost_[k] = *a.cost;
        cost_sum += *a.cost;
        ++with_cost;
      }
      prox_[k] = -1.0;
      detour_[k] = -1.0;
      if (!a.goal_W) continue;
      const double d = (*a.goal_W - e.p_WE).norm();  // m; the same bits as |p - g|
      if (want_prox && std::isfinite(d)) {
        prox_[k] = params_.fused_lambda * d / (d + params_.d0);
        prox_sum += prox_[k];
        ++with_prox;
      }
      if (want_path) {
        // detour(): |i| + |p + i - g| - |p - g|, clamped at 0 when finite.
        const double dt = step + (ahead_W - *a.goal_W).norm() - d;
        if (std::isfinite(dt)) {
          detour_[k] = std::max(dt, 0.0);
          detour_sum += detour_[k];
          ++with_detour;
        }
      }
    }
    costs_ = with_cost > 0;
    path_ = want_path && with_detour > 0;
    if (!costs_ && !path_) return false;
    cost_mean_ = costs_ ? cost_sum / static_cast<double>(with_cost) : 0.0;
    proximity_ = costs_ && want_prox && with_prox > 0;
    prox_mean_ = proximity_ ? prox_sum / static_cast<double>(with_prox) : 0.0;
    detour_mean_ = path_ ? detour_sum / static_cast<double>(with_detour) : 0.0;
    return true;
  }
  std::vector<double> cost_, detour_, log_, prox_;
  std::vector<std::uint8_t> has_cost_;
  bool costs_ = false, path_ = false, proximity_ = false;
  double cost_mean_ = 0, prox_mean_ = 0, detour_mean_ = 0;
  std::vector<double> q_;  // the filter's own belief; p_ is what it reports
};

}  // namespace

std::unique_ptr<Recognizer> make_recognizer(RecognizerKind kind, const RecognizerParams& params) {
  switch (kind) {
    case RecognizerKind::kArgmax:
    case RecognizerKind::kBayes:
      return std::make_unique<CostRecognizer>(kind, params);
    case RecognizerKind::kMaxent:
      return std::make_unique<MaxentRecognizer>(params);
    case RecognizerKind::kFused:
      return std::make_unique<FusedRecognizer>(params);
  }
  return nullptr;
}

}  // namespace mdesc::recognize
