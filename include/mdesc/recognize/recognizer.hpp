#pragma once
// Recognizers (docs/recognition.md): turn each sample's
// per-action motion costs into a belief over the feasible actions. They see only numbers, not
// geometry or PDDL: the engine (engine.hpp) computes the costs and keeps the feasible set.

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

namespace mdesc::recognize {

enum class RecognizerKind : std::uint8_t { kArgmax, kBayes, kMaxent, kFused };

/// "argmax", "bayes", "maxent", "fused".
std::string_view recognizer_name(RecognizerKind k);
std::optional<RecognizerKind> parse_recognizer(std::string_view s);
/// Every recognizer, in the order `--recognizer all` runs them (the default first).
inline constexpr RecognizerKind kAllRecognizers[] = {RecognizerKind::kFused, RecognizerKind::kBayes,
                                                     RecognizerKind::kArgmax,
                                                     RecognizerKind::kMaxent};
/// The recognizer used when none is chosen.
inline constexpr RecognizerKind kDefaultRecognizer = RecognizerKind::kFused;

/// Every tunable of the recognizers, with the documented defaults (docs/recognition.md). The
/// time constants count moving time: the seconds of samples that carried evidence.
struct RecognizerParams {
  double beta = 8.0;              ///< argmax/bayes: evidence per unit cost, per sample (1)
  double tau = 0.5;               ///< bayes: belief decay time constant, in moving time (s)
  double maxent_beta = 320;       ///< maxent: rationality per metre of detour (1/m)
  double maxent_tau = 0;          ///< maxent: decay toward uniform in moving time (s); 0 = none
  double max_probability = 0.99;  ///< maxent: cap on any goal's probability (ada_assistance_policy)
  /// maxent: look-ahead (s): the commanded velocity is projected this far (i = v H) to score
  /// the path toward each goal; 0 = one sample ahead (i = v dt).
  double horizon = 0;
  /// fused: evidence per unit descriptor cost, per 10 ms of motion (1).
  double fused_beta = 0.025;
  /// fused: rationality per metre of detour of the projected step (1/m), per 10 ms of motion.
  double fused_beta_g = 320;
  /// fused: look-ahead of its path term (s); 0 = one sample.
  double fused_horizon = 0.02;
  /// fused: mean moving time between changes of intention (s); the hazard of a switch in a
  /// sample of moving time dt is 1 - exp(-dt / switch_time). 0 = the intention never changes.
  double switch_time = 2.8;
  /// fused: share of probability spread evenly over the feasible actions in what it reports
  /// (calibration: a long run of misleading evidence never makes it certain), in [0, 1).
  double fused_floor = 0.03;
  /// fused: weight of its proximity term fused_lambda * d/(d + d0) added to the descriptor
  /// cost, d the distance from the hand to the action's goal (1); the shared `lambda` adds to
  /// every recognizer's cost instead.
  double fused_lambda = 1.0;
  double threshold = 0.5;  ///< intention needs at least this probability (bayes, maxent, fused)
  double lambda = 0.0;     ///< proximity term weight added to C_t (1)
  double d0 = 0.1;         ///< proximity term scale (m)
};

/// What one sample says about one feasible action.
struct ActionEvidence {
  /// Combined motion cost C_t(a) in [0, 1 + lambda] (descriptor costs plus the proximity
  /// term); nullopt when no call was defined in this sample or the action has no :motion.
  std::optional<double> cost;
  /// maxent: the goal point g_W (m): closest point of the first direction-of target.
  std::optional<Eigen::Vector3d> goal_W;
};

/// One sample as the recognizers see it. The engine calls update() only for samples that carry
/// evidence (some action has a defined cost): an idle sample changes no belief.
struct SampleEvidence {
  /// Moving time this sample stands for (s, > 0): the time since the previous sample, or the
  /// usual period after a gap (a gap carries no evidence).
  double dt = 0.01;
  Eigen::Vector3d p_WE = Eigen::Vector3d::Zero();  ///< end-effector position (m)
  Eigen::Vector3d v_WE = Eigen::Vector3d::Zero();  ///< commanded linear velocity (m/s)
  bool linear_idle = true;
  std::span<const ActionEvidence> actions;  ///< one per feasible action, engine order
};

/// A belief over the current feasible set; probabilities sum to 1.
class Recognizer {
 public:
  virtual ~Recognizer() = default;
  /// Restarts uniform over `n` feasible actions (after a commit or a gap).
  virtual void reset(std::size_t n) = 0;
  /// Folds one evidence-carrying sample into the belief. `e.actions.size()` must equal the
  /// reset size.
  virtual void update(const SampleEvidence& e) = 0;
  /// P(a) per feasible action, in engine order.
  std::span<const double> probabilities() const { return p_; }
  /// The intention: the most probable action if it passes the recognizer's rule.
  virtual std::optional<std::size_t> intention() const;
  RecognizerKind kind() const { return kind_; }

 protected:
  Recognizer(RecognizerKind kind, const RecognizerParams& params) : kind_(kind), params_(params) {}
  /// Index of the largest probability (lowest index on ties: deterministic).
  std::optional<std::size_t> top() const;
  RecognizerKind kind_;
  RecognizerParams params_;
  std::vector<double> p_;
};

std::unique_ptr<Recognizer> make_recognizer(RecognizerKind kind, const RecognizerParams& params);

/// In place: x -= logsumexp(x), then p = exp(x). Robust to -inf entries and to all-equal input.
void normalize_log(std::span<double> log_belief, std::span<double> p);

}  // namespace mdesc::recognize
