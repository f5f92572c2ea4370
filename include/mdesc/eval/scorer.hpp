#pragma once
// Scoring one replay of a labelled trace (`mdesc eval`): a recognize::TraceListener that turns
// every labelled sample into an eval::ScoredSample and every commit into a recognized-at-commit
// outcome, accumulated into the run's eval::Metrics for the trace.
//
// Example:
// ```
// eval::Metrics m;
// eval::TraceScorer scorer(m);
// auto replayed = recognize::replay_trace(engine, "a.ndjson", {}, scorer);
// if (replayed.error) fail(*replayed.error);   // e.g. a label the domain cannot parse (MD0703)
// ```

#include <optional>
#include <string>

#include "mdesc/eval/labels.hpp"
#include "mdesc/eval/metrics.hpp"
#include "mdesc/recognize/replay.hpp"

namespace mdesc::eval {

class TraceScorer final : public recognize::TraceListener {
 public:
  /// `into` must outlive the scorer.
  explicit TraceScorer(Metrics& into) : acc_(into) {}

  void on_record(const recognize::Engine& e, const trace::TraceRecord& r) override { label(e, r); }
  void on_sample(const recognize::Engine& e, const trace::TraceRecord& r) override;
  void on_commit(const recognize::Engine& e, const trace::TraceRecord& r,
                 const std::optional<trace::EventKind>& event,
                 const std::optional<recognize::CommitResult>& commit) override;
  void on_end(const recognize::Engine&) override { acc_.finish(); }
  bool done() const override { return labels_.failure().has_value(); }
  /// A label that names no action (MD0703): the replay stops there with this as its error.
  std::optional<recognize::RecordError> failure() const override { return labels_.failure(); }

  /// A label could not be parsed (failure() says why): the replay stopped there.
  bool failed() const { return labels_.failure().has_value(); }

 private:
  void label(const recognize::Engine& e, const trace::TraceRecord& r);

  TraceAccumulator acc_;
  LabelTracker labels_;
  std::string truth_name_;                 ///< the name of labels_.truth()
  std::optional<std::string> recognized_;  ///< see on_sample
};

}  // namespace mdesc::eval
