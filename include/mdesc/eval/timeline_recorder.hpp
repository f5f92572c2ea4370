#pragma once
// Records one trace's recognition as an Timeline (what `eval --plot` and `score --plot`
// draw): every feasible action's probability per sample, the labelled segments and the
// commits. Fed from a TraceListener's callbacks; owns no engine state.

#include <map>
#include <optional>
#include <string>

#include "mdesc/eval/plot.hpp"
#include "mdesc/recognize/engine.hpp"
#include "mdesc/recognize/replay.hpp"
#include "mdesc/trace/record.hpp"

namespace mdesc::eval {

class TimelineRecorder {
 public:
  /// `into` must outlive the recorder; the title is left to the caller.
  explicit TimelineRecorder(Timeline& into) : tl_(into) {}

  /// Every record, before sample(): a label change closes the segment in progress and may
  /// open one. A label the domain cannot parse is shown as written (score does not check
  /// labels; eval reports them before they get here).
  void label(const recognize::Engine& e, const trace::TraceRecord& r);
  /// After the engine folded in a sample at time `t`. An action not feasible now gets 0.
  void sample(const recognize::Engine& e, double t);
  /// A commit at `t`; nullopt: a grasp/release event that committed nothing.
  void commit(double t, const std::optional<std::string>& action);
  /// The end of the trace: closes the segment in progress.
  void finish() { close_segment(); }

 private:
  void close_segment();

  Timeline& tl_;
  std::map<std::string, std::size_t> series_;  ///< action name -> index into tl_.series
  std::optional<std::string> label_;           ///< the action label in force, if any
  std::optional<double> segment_start_, last_t_;
};

/// --plot of score and eval: records the timeline while another listener does the work.
class TimelineListener final : public recognize::TraceListener {
 public:
  /// `inner` and `into` must outlive the listener.
  TimelineListener(recognize::TraceListener& inner, Timeline& into) : inner_(inner), rec_(into) {}

  void on_sample(const recognize::Engine& e, const trace::TraceRecord& r) override;
  void on_record(const recognize::Engine& e, const trace::TraceRecord& r) override;
  void on_commit(const recognize::Engine& e, const trace::TraceRecord& r,
                 const std::optional<trace::EventKind>& event,
                 const std::optional<recognize::CommitResult>& commit) override;
  void on_end(const recognize::Engine& e) override;
  bool done() const override { return inner_.done(); }
  std::optional<recognize::RecordError> failure() const override { return inner_.failure(); }

 private:
  recognize::TraceListener& inner_;
  TimelineRecorder rec_;
};

}  // namespace mdesc::eval
