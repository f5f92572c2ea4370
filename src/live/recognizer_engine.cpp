#include "mdesc/live/recognizer_engine.hpp"

#include <fmt/format.h>

#include "mdesc/live/frames.hpp"

namespace mdesc::live {

RecognizerEngine::RecognizerEngine(recognize::Engine& engine, double period)
    : engine_(engine), period_(period), replay_(engine, *this) {
  outcomes_.reserve(8);
}

Intention RecognizerEngine::step(const CycleInput& in) {
  outcomes_.clear();
  commits_.clear();
  errors_.clear();
  Intention out;
  out_ = &out;
  trace::TraceRecord r = sample_record(in);
  r.objects.assign(in.objects.begin(), in.objects.end());
  // Nominal times: one period per cycle, more when deadlines were skipped (a long stall is
  // a gap: reported, no evidence).
  r.dt = last_t_ ? in.t - *last_t_ : period_;
  last_t_ = in.t;
  apply(r);
  for (const OperatorEvent e : in.events) {
    trace::TraceRecord ev;
    ev.t = in.t;
    ev.event = e == OperatorEvent::kGrasp ? trace::EventKind::kGrasp : trace::EventKind::kRelease;
    apply(ev);
  }
  for (const std::string& c : in.commits) {
    trace::TraceRecord cr;
    cr.t = in.t;
    cr.commit = c;
    apply(cr);
  }
  out_ = nullptr;
  return out;
}

const std::vector<EventOutcome>& RecognizerEngine::outcomes(const CycleRecord& c) const {
  static const std::vector<EventOutcome> kNone;
  return c.pose_valid ? outcomes_ : kNone;
}

void RecognizerEngine::apply(const trace::TraceRecord& r) {
  if (auto e = replay_.apply(r))
    errors_.push_back(fmt::format("t = {:.3f} s: {}", r.t, e->message));
}

void RecognizerEngine::on_sample(const recognize::Engine& e, const trace::TraceRecord&) {
  if (const auto i = e.intention()) {
    out_->action = e.name(*i);
    out_->p = e.scores()[*i].p;
  } else if (const auto top = e.top()) {
    out_->p = e.scores()[*top].p;  // how far the best one is from the threshold
  }
}

void RecognizerEngine::on_commit(const recognize::Engine& e, const trace::TraceRecord&,
                                 const std::optional<trace::EventKind>& event,
                                 const std::optional<recognize::CommitResult>& commit) {
  if (!event) {
    if (commit) commits_.emplace_back(e.name(commit->action), commit->feasible_after);
    return;
  }
  EventOutcome o{
      *event == trace::EventKind::kGrasp ? OperatorEvent::kGrasp : OperatorEvent::kRelease,
      std::nullopt, e.feasible().size()};
  if (commit) {
    o.commit = e.name(commit->action);
    o.feasible_after = commit->feasible_after;
    out_->commit = o.commit;
  }
  outcomes_.push_back(std::move(o));
}

}  // namespace mdesc::live
