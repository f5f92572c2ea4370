#pragma once
// Recognition metrics over labelled traces (issue 5; docs/evaluation.md, "What is
// measured"). Everything is kept as sufficient statistics (counts, sums, the list of
// per-segment times) so that results of separate runs merge exactly: merge(a, b) equals the
// result of one run over both inputs.

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace mdesc::eval {

/// What the recognizer said at one labelled moment.
struct ScoredSample {
  double t = 0;                      ///< s
  std::optional<std::string> label;  ///< ground truth; nullopt = "no action intended"
  /// The most probable action (nullopt: none feasible). On a tie it is merely the first of the
  /// tied ones, which is why `top_strict` and `evidence_backed` decide whether it counts.
  std::optional<std::string> top;
  std::optional<std::string> intention;  ///< nullopt = uncertain
  double p_truth = 0;                    ///< probability given to the label (0 if not feasible)
  /// sum over the ranked actions of (p_a - [a = label])^2 (multi-class Brier score)
  double brier = 0;
  /// The top action's probability strictly exceeds every other's (Engine::top_is_strict).
  /// False by default: a sample that does not say so is not credited.
  bool top_strict = false;
  /// The belief rests on motion evidence since its last restart, or a single action is
  /// feasible (Engine::evidence_backed).
  bool evidence_backed = false;
  double confidence = 0;  ///< probability of `top` (calibration); 0 when none is feasible
};

/// Evidence-backed top-1: the sample's top action is the label, strictly leads every other,
/// and the belief rests on evidence. A tie at the top is a miss, whatever the tie-breaking.
bool top1_correct(const ScoredSample& s);

/// The checkpoints of each labelled segment at which accuracy is reported (fractions).
inline constexpr double kCheckpoints[] = {0.1, 0.3, 0.5, 0.7, 1.0};
inline constexpr std::size_t kCheckpointCount = 5;

/// Equal-width confidence bins of the calibration statistics: [0, 0.1), ..., [0.9, 1].
/// Fixed, so that the bins of separate runs add up.
inline constexpr std::size_t kCalibrationBins = 10;

/// The bin of a confidence in [0, 1] (1 falls in the last bin).
std::size_t calibration_bin(double confidence);

/// The sufficient statistics of one confidence bin.
struct CalibrationBin {
  std::uint64_t count = 0;    ///< samples whose confidence fell in the bin
  double sum_confidence = 0;  ///< their confidences, summed
  std::uint64_t correct = 0;  ///< how many of them were evidence-backed top-1 correct
  bool operator==(const CalibrationBin&) const = default;
};

/// Sufficient statistics of one recognizer over some traces.
struct Metrics {
  std::uint64_t samples = 0;            ///< labelled samples with an action label
  std::uint64_t top1_correct = 0;       ///< evidence-backed top-1 correct (see top1_correct())
  std::uint64_t top_tied = 0;           ///< samples with a tie at the top (each a top-1 miss)
  std::uint64_t top_unbacked = 0;       ///< samples whose belief no evidence had moved yet
  std::uint64_t intention_correct = 0;  ///< intention == label (uncertain counts as wrong)
  std::uint64_t uncertain = 0;          ///< intention uncertain
  double sum_p_truth = 0;
  double sum_log_loss = 0;  ///< -ln(max(p_truth, kMinProbability))
  double sum_brier = 0;
  std::uint64_t segments = 0;  ///< labelled segments (maximal runs of one action label)
  /// evidence-backed top-1 correct at 10%..100% of each segment
  std::uint64_t checkpoint_correct[kCheckpointCount] = {};
  /// Per segment: seconds from its start until the truth is first ranked first (strictly, on
  /// evidence), and until it is ranked so for good (to the segment's end); -1 = never. Kept
  /// whole for exact merges and medians.
  std::vector<double> time_to_first;
  std::vector<double> time_to_stable;
  /// confusion[truth][predicted intention or "uncertain"]
  std::map<std::string, std::map<std::string, std::uint64_t>> confusion;
  /// Samples whose label is null ("no action intended"), and how many of those the
  /// recognizer left uncertain.
  std::uint64_t null_samples = 0;
  std::uint64_t null_uncertain = 0;
  /// Commits (a trace's commit lines and its grasp/release events) while labels were being
  /// scored, and how many of them committed the action the recognizer had last recognized on
  /// evidence before it. An event that committed nothing counts as not recognized.
  std::uint64_t commits = 0;
  std::uint64_t commits_recognized = 0;
  /// Calibration of the top probability over the labelled samples with a feasible action.
  CalibrationBin calibration[kCalibrationBins] = {};

  void merge(const Metrics& other);
};

/// log-loss floor: a truth given probability 0 costs ln(1e6) ~ 13.8 nats, not infinity.
inline constexpr double kMinProbability = 1e-6;

/// Derived figures (what the tables print); every field finite (0 when undefined).
struct Summary {
  double top1_accuracy = 0, intention_accuracy = 0, uncertain_rate = 0;
  double mean_p_truth = 0, log_loss = 0, brier = 0;
  /// Expected calibration error: sum over the bins of |correct - sum of confidence| divided by
  /// the samples in all bins (the count-weighted gap between accuracy and confidence).
  double ece = 0;
  double recognized_at_commit = 0;  ///< commits_recognized / commits
  double checkpoint_accuracy[kCheckpointCount] = {};
  std::optional<double> median_time_to_first,
      median_time_to_stable;                               ///< over segments that got there
  double reached_first_rate = 0, reached_stable_rate = 0;  ///< fraction of segments
  struct PerAction {
    std::string action;
    std::uint64_t support = 0;  ///< samples labelled with it
    double precision = 0, recall = 0;
  };
  std::vector<PerAction> per_action;  ///< sorted by action
};

Summary summarize(const Metrics& m);

/// The expected calibration error of the bins (0 when they are empty).
double expected_calibration_error(const CalibrationBin (&bins)[kCalibrationBins]);

/// Accumulates one trace's samples (in time order) into metrics, finding the labelled
/// segments. Call `finish()` at the end of the trace (and it is called on a label change).
class TraceAccumulator {
 public:
  explicit TraceAccumulator(Metrics& into) : m_(into) {}
  void add(const ScoredSample& s);
  /// A commit: ends the segment in progress (an action ends with its commit, whatever the
  /// labels say next) and counts whether `committed` (nullopt: an event that committed
  /// nothing) is `recognized`, the intention last recognized on evidence before it.
  void add_commit(const std::optional<std::string>& committed,
                  const std::optional<std::string>& recognized);
  void finish();

 private:
  void close_segment();
  struct Point {
    double t;
    bool top_is_truth;
  };
  Metrics& m_;
  bool open_ = false;                 ///< a segment is in progress
  std::optional<std::string> label_;  ///< its label
  std::vector<Point> segment_;        ///< 16 bytes a sample: long segments stay small
};

/// A fraction as the tables print it: 0.8125 -> "81.2%".
std::string percent(double fraction);

}  // namespace mdesc::eval
