#include "mdesc/eval/scorer.hpp"

#include <fmt/format.h>

namespace mdesc::eval {

void TraceScorer::on_sample(const recognize::Engine& e, const trace::TraceRecord& r) {
  label(e, r);
  // What a commit is judged against: the intention of the last sample that carried motion
  // evidence (or had one action feasible, recognized symbolically). Samples without
  // evidence (a still hand before a grasp) do not overwrite it: the belief may drift or
  // tie while the hand rests, but what was recognized is what the operator was doing.
  if (e.sample_had_evidence() || e.feasible().size() == 1)
    if (auto i = e.intention()) recognized_ = e.name(*i);
  if (!labels_.seen() || labels_.failure()) return;
  const auto scores = e.scores();
  constexpr std::size_t kNone = static_cast<std::size_t>(-1);
  std::size_t truth = kNone;  // index of the label in feasible(), if feasible
  const auto& truth_action = labels_.truth();
  if (truth_action)
    if (auto f = e.feasible_index(*truth_action)) truth = *f;
  ScoredSample s;
  s.t = r.t;
  if (truth_action) s.label = truth_name_;
  if (auto top = e.top()) {
    s.top = e.name(*top);
    s.confidence = scores[*top].p;
  }
  s.top_strict = e.top_is_strict();
  s.evidence_backed = e.evidence_backed();
  if (auto i = e.intention()) s.intention = e.name(*i);
  s.p_truth = truth != kNone ? scores[truth].p : 0.0;
  double brier = truth != kNone ? 0.0 : 1.0;  // an infeasible truth: its term is (0 - 1)^2
  for (std::size_t k = 0; k < scores.size(); ++k) {
    const double d = scores[k].p - (k == truth ? 1.0 : 0.0);
    brier += d * d;
  }
  s.brier = truth_action ? brier : 0.0;
  acc_.add(s);
}

void TraceScorer::on_commit(const recognize::Engine& e, const trace::TraceRecord&,
                            const std::optional<trace::EventKind>&,
                            const std::optional<recognize::CommitResult>& commit) {
  std::optional<std::string> committed;
  if (commit) committed = e.name(commit->action);
  // Commits before the first label are not scored, like the samples there.
  if (labels_.seen() && !labels_.failure())
    acc_.add_commit(committed, recognized_);
  else
    acc_.finish();
  recognized_.reset();  // the next action starts unrecognized
}

void TraceScorer::label(const recognize::Engine& e, const trace::TraceRecord& r) {
  if (labels_.update(e, r)) truth_name_ = labels_.truth() ? e.name(*labels_.truth()) : "";
}

}  // namespace mdesc::eval
