#pragma once
// Recognition metrics over labelled traces (issue 5; anchors.md lists what a serious
// evaluation reports). Everything is kept as sufficient statistics (counts, sums, the list of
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
  double t = 0;                          ///< s
  std::optional<std::string> label;      ///< ground truth; nullopt = "no action intended"
  std::optional<std::string> top;        ///< the most probable action (nullopt: none feasible)
  std::optional<std::string> intention;  ///< nullopt = uncertain
  double p_truth = 0;                    ///< probability given to the label (0 if not feasible)
  /// sum over the ranked actions of (p_a - [a = label])^2 (multi-class Brier score)
  double brier = 0;
};

/// The checkpoints of each labelled segment at which accuracy is reported (fractions).
inline constexpr double kCheckpoints[] = {0.1, 0.3, 0.5, 0.7, 1.0};
inline constexpr std::size_t kCheckpointCount = 5;

/// Sufficient statistics of one recognizer over some traces.
struct Metrics {
  std::uint64_t samples = 0;          ///< labelled samples with an action label
  std::uint64_t top1_correct = 0;     ///< top == label
  std::uint64_t intention_correct = 0;  ///< intention == label (uncertain counts as wrong)
  std::uint64_t uncertain = 0;        ///< intention uncertain
  double sum_p_truth = 0;
  double sum_log_loss = 0;            ///< -ln(max(p_truth, kMinProbability))
  double sum_brier = 0;
  std::uint64_t segments = 0;         ///< labelled segments (maximal runs of one action label)
  std::uint64_t checkpoint_correct[kCheckpointCount] = {};  ///< top == label at 10%..100%
  /// Per segment: seconds from its start until the truth is first ranked first, and until it
  /// is ranked first for good (to the segment's end); -1 = never. Kept whole for exact merges
  /// and medians.
  std::vector<double> time_to_first;
  std::vector<double> time_to_stable;
  /// confusion[truth][predicted intention or "uncertain"]
  std::map<std::string, std::map<std::string, std::uint64_t>> confusion;
  /// Samples whose label is null ("no action intended"), and how many of those the
  /// recognizer left uncertain.
  std::uint64_t null_samples = 0;
  std::uint64_t null_uncertain = 0;

  void merge(const Metrics& other);
};

/// log-loss floor: a truth given probability 0 costs ln(1e6) ~ 13.8 nats, not infinity.
inline constexpr double kMinProbability = 1e-6;

/// Derived figures (what the tables print); every field finite (0 when undefined).
struct Summary {
  double top1_accuracy = 0, intention_accuracy = 0, uncertain_rate = 0;
  double mean_p_truth = 0, log_loss = 0, brier = 0;
  double checkpoint_accuracy[kCheckpointCount] = {};
  std::optional<double> median_time_to_first, median_time_to_stable;  ///< over segments that got there
  double reached_first_rate = 0, reached_stable_rate = 0;  ///< fraction of segments
  struct PerAction {
    std::string action;
    std::uint64_t support = 0;  ///< samples labelled with it
    double precision = 0, recall = 0;
  };
  std::vector<PerAction> per_action;  ///< sorted by action
};

Summary summarize(const Metrics& m);

/// Accumulates one trace's samples (in time order) into metrics, finding the labelled
/// segments. Call `finish()` at the end of the trace (and it is called on a label change).
class TraceAccumulator {
 public:
  explicit TraceAccumulator(Metrics& into) : m_(into) {}
  void add(const ScoredSample& s);
  void finish();

 private:
  void close_segment();
  struct Point {
    double t;
    bool top_is_truth;
  };
  Metrics& m_;
  bool open_ = false;                   ///< a segment is in progress
  std::optional<std::string> label_;    ///< its label
  std::vector<Point> segment_;          ///< 16 bytes a sample: long segments stay small
};

}  // namespace mdesc::eval
