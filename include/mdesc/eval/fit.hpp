#pragma once
// Fitting recognizer parameters to labelled traces (`mdesc fit`): maximum likelihood of the
// labels (mean log-loss of the probability given to the labelled action) or evidence-backed
// top-1, with k-fold cross-validation by trace, so that the reported figure is measured on
// traces the fit never saw.
//
// Example:
// ```
// std::vector<eval::FitTrace> traces = ...;          // task + model + path of each trace
// eval::FitOptions o;
// o.recognizer = recognize::RecognizerKind::kFused;
// eval::FitReport r = eval::fit(traces, o, {});
// if (r.error) fail(r.error->to_string());   // a trace problem, located (MD07xx)
// // r.params: fitted on every trace; r.cv: the held-out figures; r.defaults: the defaults'
// ```

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "mdesc/recognize/engine.hpp"
#include "mdesc/recognize/params.hpp"
#include "mdesc/recognize/replay.hpp"

namespace mdesc::eval {

/// One labelled trace and the (domain, world) it is scored against.
struct FitTrace {
  const ground::Task* task = nullptr;
  const recognize::MotionModel* model = nullptr;
  std::string path;
  /// The records read once (load_fit_traces); null: the file is read at every replay.
  std::shared_ptr<const recognize::RecordedTrace> recorded;
};

/// Reads every trace into memory once, so that a fit's many replays skip parsing. Returns the
/// first trace problem, located in its file, or nothing.
std::optional<recognize::ReplayError> load_fit_traces(std::vector<FitTrace>& traces,
                                                      double max_gap);

/// How well some parameters explain the labels of some traces (sums: they add up over traces).
struct LabelScore {
  std::uint64_t samples = 0;       ///< samples with an action label
  std::uint64_t top1_correct = 0;  ///< evidence-backed, strict top action == label
  double sum_log_loss = 0;         ///< -ln max(p(label), 1e-6)
  /// A trace could not be replayed: the first such problem, located (a label that names no
  /// action is MD0703, as in score and eval).
  std::optional<recognize::ReplayError> error;
  void add(const LabelScore& o);
  double log_loss() const { return samples ? sum_log_loss / static_cast<double>(samples) : 0.0; }
  double top1() const {
    return samples ? static_cast<double>(top1_correct) / static_cast<double>(samples) : 0.0;
  }
};

/// Replays one trace with `options` and scores its labels. Samples before the first label and
/// samples labelled null are not scored.
LabelScore score_labels(const FitTrace& trace, const recognize::EngineOptions& options);

enum class FitObjective : std::uint8_t { kLogLoss, kTop1 };
std::string_view objective_name(FitObjective o);  ///< "log-loss", "top1"

struct FitOptions {
  recognize::RecognizerKind recognizer = recognize::kDefaultRecognizer;
  /// The starting point, and the values of the parameters that are not fitted.
  recognize::EngineOptions start;
  FitObjective objective = FitObjective::kLogLoss;
  unsigned folds = 5;  ///< k of k-fold cross-validation by trace (fewer traces: one per fold)
  unsigned jobs = 1;   ///< traces replayed at once
  unsigned max_evaluations = 400;  ///< per fit: replays of the training traces
};

struct FitResult {
  recognize::EngineOptions params;  ///< the fitted parameters
  LabelScore train;                 ///< their score on the traces they were fitted on
  unsigned evaluations = 0;
};

/// Fits the parameters of `options.recognizer` (recognize::fitted_params) to `traces` by a
/// pattern search on a log scale, from options.start.
FitResult fit_params(const std::vector<FitTrace>& traces, const FitOptions& options);

/// The fold of trace `index` among `count` traces in `folds` folds: traces are dealt to the
/// folds in turn (index mod k), so every fold holds traces from across the list.
unsigned fold_of(std::size_t index, unsigned folds);
/// The number of folds actually used for `count` traces (at most one per trace; 0: no CV).
unsigned effective_folds(std::size_t count, unsigned folds);

/// One fold of the cross-validation: the traces a fit sees and those it is scored on.
struct CvSplit {
  std::vector<std::size_t> train, test;
};
/// The splits fit() uses for `count` traces: every trace is in exactly one test set and in
/// no training set of its own fold.
std::vector<CvSplit> cv_splits(std::size_t count, unsigned folds);

/// Progress: (what, done, total) — called from the calling thread.
using FitProgress = std::function<void(std::string_view, std::size_t, std::size_t)>;

struct FitReport {
  recognize::RecognizerKind recognizer = recognize::kDefaultRecognizer;
  recognize::EngineOptions params;  ///< fitted on every trace
  LabelScore cv;                    ///< held-out score of the per-fold fits (summed over folds)
  LabelScore defaults;              ///< the starting parameters on every trace
  LabelScore train;                 ///< `params` on every trace
  unsigned folds = 0;
  unsigned evaluations = 0;
  std::optional<recognize::ReplayError> error;  ///< a trace problem: nothing else is set
};

/// Cross-validates (one fit per fold, scored on that fold's traces only) and fits once more on
/// every trace for the parameters reported.
FitReport fit(const std::vector<FitTrace>& traces, const FitOptions& options,
              const FitProgress& progress);

/// fit() of `options.recognizer`, or with `every_recognizer` of each of
/// recognize::kAllRecognizers in turn, side by side (`--recognizer all`); stops after a fit
/// that fails, whose report (the last) has the error.
std::vector<FitReport> fit_each(const std::vector<FitTrace>& traces, bool every_recognizer,
                                FitOptions options, const FitProgress& progress);

/// The objective a fit minimises for `score` (lower is better).
double objective_value(const LabelScore& score, FitObjective objective);

/// The score a report is judged by: the held-out one, or the training one without CV.
const LabelScore& judged_score(const FitReport& report);
/// The index of the best of `reports` (not empty) by the judged objective; the first on a tie.
std::size_t best_report(const std::vector<FitReport>& reports, FitObjective objective);

/// The comparison table `mdesc fit` prints: a heading line, one row per report (the best
/// marked when there are several), and what the columns mean.
std::string render_fit_table(const std::vector<FitReport>& reports, FitObjective objective,
                             std::size_t trace_count);

/// The PARAMS.json document of `report` (recognize::read_params_file reads it back), with
/// the fit's figures beside the parameters; two-space indented, ending in a newline.
std::string fit_params_document(const FitReport& report, FitObjective objective,
                                std::size_t trace_count);

}  // namespace mdesc::eval
