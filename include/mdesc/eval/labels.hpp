#pragma once
// The ground truth of a labelled trace as a replay reaches it: a `label` line sets the action
// the operator intended from then on, `null` clears it. A label that names no grounded action
// of the domain and world fails the replay there (MD0703, located by the replay). Shared by
// the trace scorer of score/eval and the label scorer of fit.

#include <optional>

#include "mdesc/ground/grounder.hpp"
#include "mdesc/recognize/engine.hpp"
#include "mdesc/recognize/replay.hpp"
#include "mdesc/trace/record.hpp"

namespace mdesc::eval {

class LabelTracker {
 public:
  /// Takes the label change of `r`, if any. True when one was taken (a null label too);
  /// false without one, or once a label failed.
  bool update(const recognize::Engine& e, const trace::TraceRecord& r);

  /// The labelled action in force; none before the first label, after null, or after failure.
  const std::optional<ground::GroundAction>& truth() const { return truth_; }
  /// True once a label line was taken: samples before the first are not scored.
  bool seen() const { return seen_; }
  const std::optional<recognize::RecordError>& failure() const { return failure_; }

 private:
  std::optional<ground::GroundAction> truth_;
  std::optional<recognize::RecordError> failure_;
  bool seen_ = false;
};

}  // namespace mdesc::eval
