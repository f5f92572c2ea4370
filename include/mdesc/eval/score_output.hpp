#pragma once
// The output of `mdesc score`: per sample the ranked feasible actions (text, NDJSON or CSV),
// or with `summary` the segments of stable intention; commits and events as lines of their
// own. A ScoreWriter is the replay's listener and formats into a buffer the caller owns and
// prints, so that the command decides when the text is written (streamed, or kept in order
// when traces are scored at once).
//
// Example:
// ```
// fmt::memory_buffer out;
// eval::ScoreWriter writer({eval::ScoreFormat::kNdjson}, "run1.trace.ndjson", false, 3, out);
// recognize::replay_trace(engine, "run1.trace.ndjson", {}, writer);
// std::cout.write(out.data(), out.size());
// ```

#include <fmt/format.h>

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "mdesc/diag/expected.hpp"
#include "mdesc/ground/task.hpp"
#include "mdesc/recognize/engine.hpp"
#include "mdesc/recognize/replay.hpp"

namespace mdesc::eval {

enum class ScoreFormat { kText, kNdjson, kCsv };

struct ScoreOutputOptions {
  ScoreFormat format = ScoreFormat::kText;
  bool summary = false;  ///< segments of stable intention instead of every sample
  std::size_t top = 3;   ///< ranked actions per sample; 0 = all feasible
};

/// The one header line of the CSV output (all traces share it; a `trace` column first when
/// there are several). Per sample: `csv_columns` ranked (action, cost, p) triples, empty
/// where fewer are feasible. Commits and events are rows of their own, by `kind`.
std::string score_csv_header(bool summary, bool many, std::size_t csv_columns);

/// The ranked triples per CSV row: `top`, or with top 0 (all) the most actions any of
/// `tasks` can have feasible, those reachable in its world (relaxed reachability bounds the
/// feasible set of every state a trace's commits can lead to). Each task is grounded once.
/// MD0803 when grounding one is too big.
diag::Expected<std::size_t> score_csv_columns(std::size_t top, bool summary,
                                              std::vector<const ground::Task*> tasks);

/// Formats one trace's scores into `out` as the replay tells of its records.
class ScoreWriter final : public recognize::TraceListener {
 public:
  /// `trace` names the trace in the output when `many`; `out` must outlive the writer.
  ScoreWriter(const ScoreOutputOptions& options, std::string trace, bool many,
              std::size_t csv_columns, fmt::memory_buffer& out);

  void on_sample(const recognize::Engine& e, const trace::TraceRecord& r) override;
  void on_commit(const recognize::Engine& e, const trace::TraceRecord& r,
                 const std::optional<trace::EventKind>& event,
                 const std::optional<recognize::CommitResult>& commit) override;
  void on_end(const recognize::Engine&) override;

 private:
  std::size_t width(const recognize::Engine& e);
  void rank(std::span<const recognize::ActionScore> scores);
  void sample_ndjson(const recognize::Engine& e, const trace::TraceRecord& r,
                     std::optional<std::size_t> intention, double p);
  void sample_csv(const recognize::Engine& e, const trace::TraceRecord& r,
                  std::optional<std::size_t> intention, double p);
  void sample_text(const recognize::Engine& e, const trace::TraceRecord& r,
                   std::optional<std::size_t> intention, double p);
  void summarize(const recognize::Engine& e, double t, std::optional<std::size_t> intention);
  void close_segment();

  ScoreOutputOptions o_;
  std::string trace_;
  bool many_;
  std::size_t csv_columns_;  ///< ranked triples per CSV row (the header's)
  fmt::memory_buffer& out_;
  std::vector<std::size_t> order_;
  bool text_header_ = false;
  std::size_t width_ = 0;
  const void* feasible_seen_ = nullptr;
  bool seg_open_ = false;
  std::string seg_name_;
  double seg_start_ = 0, seg_end_ = 0, seg_pmax_ = 0;
  std::size_t seg_samples_ = 0;
};

}  // namespace mdesc::eval
