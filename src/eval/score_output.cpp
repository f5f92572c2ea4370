#include "mdesc/eval/score_output.hpp"

#include <algorithm>
#include <iterator>
#include <numeric>

#include "mdesc/ground/grounder.hpp"
#include "mdesc/ground/limits.hpp"
#include "mdesc/trace/text_fields.hpp"

namespace mdesc::eval {
namespace {

using trace::csv_field;
using trace::json_number;
using trace::json_string;
using trace::json_value;

std::string opt_number(const std::optional<double>& v) { return v ? json_value(*v) : "null"; }

}  // namespace

std::string score_csv_header(bool summary, bool many, std::size_t csv_columns) {
  std::string s = many ? "trace," : "";
  if (summary) return s + "kind,start,end,intention,p_max,samples,feasible\n";
  s += "kind,t,intention,p,feasible";
  for (std::size_t j = 1; j <= csv_columns; ++j) s += fmt::format(",action{0},cost{0},p{0}", j);
  return s + "\n";
}

diag::Expected<std::size_t> score_csv_columns(std::size_t top, bool summary,
                                              std::vector<const ground::Task*> tasks) {
  if (top != 0 || summary) return top;
  // Traces of one world share its task: each world is grounded once.
  std::sort(tasks.begin(), tasks.end());
  tasks.erase(std::unique(tasks.begin(), tasks.end()), tasks.end());
  std::size_t columns = 0;
  try {
    for (const ground::Task* t : tasks)
      columns = std::max(columns, ground::Grounder(*t).reachable().size());
  } catch (const ground::GroundingLimitExceeded& e) {
    return std::move(diag::failure(diag::DiagId::GroundingLimit, e.what())
                         .note("give --top N for a CSV of N ranked actions"));
  }
  return columns;
}

ScoreWriter::ScoreWriter(const ScoreOutputOptions& options, std::string trace, bool many,
                         std::size_t csv_columns, fmt::memory_buffer& out)
    : o_(options), trace_(std::move(trace)), many_(many), csv_columns_(csv_columns), out_(out) {}

void ScoreWriter::on_sample(const recognize::Engine& e, const trace::TraceRecord& r) {
  const auto scores = e.scores();
  const auto intention = e.intention();
  // A gap is reported, never a reset: the pause carried no evidence and the belief is kept.
  if (e.after_gap() && o_.format == ScoreFormat::kText) {
    if (o_.summary) close_segment();
    fmt::format_to(std::back_inserter(out_),
                   "{:>8.3f}  gap: {:.3f} s without samples (no evidence; the belief is kept)\n",
                   r.t, e.last_dt());
  }
  if (o_.summary) {
    summarize(e, r.t, intention);
    return;
  }
  rank(scores);
  const double p = intention ? scores[*intention].p : (order_.empty() ? 0.0 : scores[order_[0]].p);
  switch (o_.format) {
    case ScoreFormat::kNdjson:
      sample_ndjson(e, r, intention, p);
      break;
    case ScoreFormat::kCsv:
      sample_csv(e, r, intention, p);
      break;
    case ScoreFormat::kText:
      sample_text(e, r, intention, p);
      break;
  }
}

void ScoreWriter::sample_ndjson(const recognize::Engine& e, const trace::TraceRecord& r,
                                std::optional<std::size_t> intention, double p) {
  const auto scores = e.scores();
  auto it = std::back_inserter(out_);
  fmt::format_to(it, "{{");
  if (many_) fmt::format_to(it, "\"trace\":{},", json_string(trace_));
  fmt::format_to(it, "\"t\":{},", json_number(r.t));
  if (e.after_gap()) fmt::format_to(it, "\"gap\":{},", json_number(e.last_dt()));
  fmt::format_to(it, "\"intention\":{},\"p\":{},\"ranking\":[",
                 intention ? json_string(e.name(*intention)) : "null", json_value(p));
  for (std::size_t k = 0; k < order_.size(); ++k) {
    const auto& s = scores[order_[k]];
    fmt::format_to(it, "{}{{\"action\":{},\"cost\":{},\"p\":{}}}", k ? "," : "",
                   json_string(e.name(order_[k])), opt_number(s.cost), json_value(s.p));
  }
  fmt::format_to(it, "]}}\n");
}

void ScoreWriter::sample_csv(const recognize::Engine& e, const trace::TraceRecord& r,
                             std::optional<std::size_t> intention, double p) {
  const auto scores = e.scores();
  auto it = std::back_inserter(out_);
  if (many_) fmt::format_to(it, "{},", csv_field(trace_));
  fmt::format_to(it, "sample,{},{},{},{}", json_number(r.t),
                 intention ? csv_field(e.name(*intention)) : "uncertain", json_value(p),
                 e.feasible().size());
  for (std::size_t k = 0; k < csv_columns_; ++k) {
    if (k < order_.size()) {
      const auto& s = scores[order_[k]];
      fmt::format_to(it, ",{},{},{}", csv_field(e.name(order_[k])),
                     s.cost ? json_value(*s.cost) : "", json_value(s.p));
    } else {
      fmt::format_to(it, ",,,");
    }
  }
  fmt::format_to(it, "\n");
}

void ScoreWriter::sample_text(const recognize::Engine& e, const trace::TraceRecord& r,
                              std::optional<std::size_t> intention, double p) {
  const auto scores = e.scores();
  auto it = std::back_inserter(out_);
  if (!text_header_) {
    text_header_ = true;
    if (many_) fmt::format_to(it, "# {}\n", trace_);
    fmt::format_to(it, "{:>8}  {:<{}}  {:>5}  {}\n", "t", "intention", width(e), "p", "runner-up");
  }
  std::string runner;
  for (std::size_t k = 0; k < order_.size(); ++k) {
    if (intention && order_[k] == *intention) continue;
    runner = fmt::format("{} {:.2f}", e.name(order_[k]), scores[order_[k]].p);
    break;
  }
  fmt::format_to(it, "{:>8.3f}  {:<{}}  {:>5.2f}  {}\n", r.t,
                 intention ? e.name(*intention) : std::string("uncertain"), width(e), p, runner);
}

void ScoreWriter::on_commit(const recognize::Engine& e, const trace::TraceRecord& r,
                            const std::optional<trace::EventKind>& event,
                            const std::optional<recognize::CommitResult>& commit) {
  if (o_.summary) close_segment();
  const std::string what = commit ? e.name(commit->action) : std::string();
  auto it = std::back_inserter(out_);
  switch (o_.format) {
    case ScoreFormat::kNdjson:
      fmt::format_to(it, "{{");
      if (many_) fmt::format_to(it, "\"trace\":{},", json_string(trace_));
      fmt::format_to(it, "\"t\":{}", json_number(r.t));
      if (event) fmt::format_to(it, ",\"event\":\"{}\"", trace::event_name(*event));
      if (commit)
        fmt::format_to(it, ",\"commit\":{},\"feasible\":{}}}\n", json_string(what),
                       commit->feasible_after);
      else
        fmt::format_to(it, ",\"unresolved\":true}}\n");
      break;
    case ScoreFormat::kCsv: {
      // A row of its own: the event (or "commit" for a trace's commit line), the action
      // committed ("unresolved" when none), and the number of actions feasible after it.
      if (many_) fmt::format_to(it, "{},", csv_field(trace_));
      const std::string_view kind = event ? trace::event_name(*event) : "commit";
      const std::string action = commit ? csv_field(what) : std::string("unresolved");
      const std::string feasible =
          commit ? fmt::format("{}", commit->feasible_after) : std::string();
      if (o_.summary)
        fmt::format_to(it, "{},{},{},{},,,{}\n", kind, json_number(r.t), json_number(r.t), action,
                       feasible);
      else
        fmt::format_to(it, "{},{},{},,{}{}\n", kind, json_number(r.t), action, feasible,
                       std::string(3 * csv_columns_, ','));
      break;
    }
    case ScoreFormat::kText:
      fmt::format_to(
          it, "{:>8.3f}  {}{}\n", r.t,
          event ? fmt::format("{}: ", trace::event_name(*event)) : std::string(),
          commit ? fmt::format("commit {} ({} feasible now)", what, commit->feasible_after)
                 : std::string("unresolved (nothing recognized that it ends), nothing committed"));
      break;
  }
}

void ScoreWriter::on_end(const recognize::Engine&) {
  if (o_.summary) close_segment();
}

std::size_t ScoreWriter::width(const recognize::Engine& e) {
  if (width_ == 0 || feasible_seen_ != &e.feasible()) {
    std::size_t w = 9;
    for (std::size_t k = 0; k < e.feasible().size(); ++k) w = std::max(w, e.name(k).size());
    width_ = std::min<std::size_t>(w, 60);
    feasible_seen_ = &e.feasible();
  }
  return width_;
}

void ScoreWriter::rank(std::span<const recognize::ActionScore> scores) {
  order_.resize(scores.size());
  std::iota(order_.begin(), order_.end(), std::size_t{0});
  const std::size_t k = o_.top ? std::min(o_.top, order_.size()) : order_.size();
  auto better = [&](std::size_t a, std::size_t b) {
    return scores[a].p != scores[b].p ? scores[a].p > scores[b].p : a < b;
  };
  std::partial_sort(order_.begin(), order_.begin() + static_cast<std::ptrdiff_t>(k), order_.end(),
                    better);
  order_.resize(k);
}

// ---- summary: segments of stable intention

void ScoreWriter::summarize(const recognize::Engine& e, double t,
                            std::optional<std::size_t> intention) {
  std::string name = intention ? e.name(*intention) : std::string("uncertain");
  const double p = intention ? e.scores()[*intention].p : 0.0;
  if (seg_open_ && name == seg_name_) {
    seg_end_ = t;
    seg_pmax_ = std::max(seg_pmax_, p);
    ++seg_samples_;
    return;
  }
  close_segment();
  seg_open_ = true;
  seg_name_ = std::move(name);
  seg_start_ = seg_end_ = t;
  seg_pmax_ = p;
  seg_samples_ = 1;
}

void ScoreWriter::close_segment() {
  if (!seg_open_) return;
  seg_open_ = false;
  auto it = std::back_inserter(out_);
  const bool uncertain = seg_name_ == "uncertain";
  switch (o_.format) {
    case ScoreFormat::kNdjson:
      fmt::format_to(it, "{{");
      if (many_) fmt::format_to(it, "\"trace\":{},", json_string(trace_));
      fmt::format_to(it, "\"start\":{},\"end\":{},\"intention\":{},\"p_max\":{},\"samples\":{}}}\n",
                     json_number(seg_start_), json_number(seg_end_),
                     uncertain ? "null" : json_string(seg_name_), json_value(seg_pmax_),
                     seg_samples_);
      break;
    case ScoreFormat::kCsv:
      if (many_) fmt::format_to(it, "{},", csv_field(trace_));
      fmt::format_to(it, "segment,{},{},{},{},{},\n", json_number(seg_start_),
                     json_number(seg_end_), csv_field(seg_name_), json_value(seg_pmax_),
                     seg_samples_);
      break;
    case ScoreFormat::kText:
      if (!text_header_) {
        text_header_ = true;
        if (many_) fmt::format_to(it, "# {}\n", trace_);
        fmt::format_to(it, "{:>8}  {:>8}  {:<32}  {:>5}\n", "start", "end", "intention", "p_max");
      }
      fmt::format_to(it, "{:>8.3f}  {:>8.3f}  {:<32}  {}\n", seg_start_, seg_end_, seg_name_,
                     uncertain ? std::string("    -") : fmt::format("{:>5.2f}", seg_pmax_));
      break;
  }
}

}  // namespace mdesc::eval
