#pragma once
// Scoring one replay of a labelled trace (`mdesc eval`): a recognize::TraceListener that turns
// every labelled sample into an eval::ScoredSample and every commit into a recognized-at-commit
// outcome, accumulated into the run's eval::Metrics for the trace.
//
// Example:
// ```
// eval::Metrics m;
// std::string errors;
// eval::TraceScorer scorer(m, "a.ndjson", errors);
// recognize::replay_trace(engine, "a.ndjson", {}, scorer);
// if (scorer.failed()) fail(errors);   // a label the domain cannot parse
// ```

#include <optional>
#include <string>

#include "mdesc/eval/metrics.hpp"
#include "mdesc/recognize/replay.hpp"

namespace mdesc::eval {

class TraceScorer final : public recognize::TraceListener {
 public:
  /// `into` and `errors` must outlive the scorer; `shown` names the trace in the error lines
  /// ("SHOWN:LINE: error: label: ...\n") appended to `errors`.
  TraceScorer(Metrics& into, std::string shown, std::string& errors)
      : acc_(into), shown_(std::move(shown)), errors_(errors) {}

  void on_record(const recognize::Engine& e, const trace::TraceRecord& r) override { label(e, r); }
  void on_sample(const recognize::Engine& e, const trace::TraceRecord& r) override;
  void on_commit(const recognize::Engine& e, const trace::TraceRecord& r,
                 const std::optional<trace::EventKind>& event,
                 const std::optional<recognize::CommitResult>& commit) override;
  void on_end(const recognize::Engine&) override { acc_.finish(); }
  bool done() const override { return failed_; }

  /// A label could not be parsed (its error line is in `errors`): the replay stopped there.
  bool failed() const { return failed_; }

 private:
  void label(const recognize::Engine& e, const trace::TraceRecord& r);

  TraceAccumulator acc_;
  std::string shown_;
  std::string& errors_;
  bool labelled_ = false;  ///< a label was seen (samples before the first are not scored)
  bool failed_ = false;
  std::optional<ground::GroundAction> truth_;
  std::string truth_name_;
  std::optional<std::string> recognized_;  ///< see on_sample
};

}  // namespace mdesc::eval
