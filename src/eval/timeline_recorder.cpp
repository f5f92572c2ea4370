#include "mdesc/eval/timeline_recorder.hpp"

namespace mdesc::eval {

void TimelineRecorder::label(const recognize::Engine& e, const trace::TraceRecord& r) {
  if (r.label_change == trace::LabelChange::kNone) return;
  close_segment();
  label_.reset();
  if (r.label_change == trace::LabelChange::kNull) return;
  // The engine's spelling, so that a segment is named like the series that should win it.
  auto parsed = e.parse_action(r.label);
  label_ = parsed ? e.name(*parsed) : r.label;
  segment_start_ = r.t;
}

void TimelineRecorder::sample(const recognize::Engine& e, double t) {
  const std::size_t n = tl_.t.size();
  tl_.t.push_back(t);
  last_t_ = t;
  const auto scores = e.scores();
  for (std::size_t k = 0; k < scores.size(); ++k) {
    auto [it, fresh] = series_.try_emplace(e.name(k), tl_.series.size());
    if (fresh) tl_.series.push_back({it->first, std::vector<double>(n, 0.0)});
    tl_.series[it->second].p.push_back(scores[k].p);
  }
  for (auto& s : tl_.series) s.p.resize(n + 1, 0.0);  // not feasible now: 0
}

void TimelineRecorder::commit(double t, const std::optional<std::string>& action) {
  tl_.commits.push_back({t, action.value_or(std::string())});
}

void TimelineRecorder::close_segment() {
  if (label_ && segment_start_ && last_t_ && *last_t_ >= *segment_start_)
    tl_.segments.push_back({*segment_start_, *last_t_, *label_});
  segment_start_.reset();
}

void TimelineListener::on_sample(const recognize::Engine& e, const trace::TraceRecord& r) {
  rec_.label(e, r);
  rec_.sample(e, r.t);
  inner_.on_sample(e, r);
}

void TimelineListener::on_record(const recognize::Engine& e, const trace::TraceRecord& r) {
  rec_.label(e, r);
  inner_.on_record(e, r);
}

void TimelineListener::on_commit(const recognize::Engine& e, const trace::TraceRecord& r,
                                 const std::optional<trace::EventKind>& event,
                                 const std::optional<recognize::CommitResult>& commit) {
  rec_.commit(r.t, commit ? std::optional<std::string>(e.name(commit->action)) : std::nullopt);
  inner_.on_commit(e, r, event, commit);
}

void TimelineListener::on_end(const recognize::Engine& e) {
  rec_.finish();
  inner_.on_end(e);
}

}  // namespace mdesc::eval
