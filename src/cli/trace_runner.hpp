#pragma once
// Runs one recorded trace through a recognition engine, applying each record's parts in the
// order formats.md gives (objects, label, sample, event, commit), and tells a listener what
// happened. Shared by score, eval and explain --trace.

#include <functional>
#include <optional>
#include <string>

#include "mdesc/recognize/engine.hpp"
#include "mdesc/trace/reader.hpp"
#include "mdesc/trace/record.hpp"
#include "session.hpp"

namespace mdesc::cli {

class TraceListener {
 public:
  virtual ~TraceListener() = default;
  /// After the engine folded in the record's sample (labels in `r` are already current).
  virtual void on_sample(const recognize::Engine&, const trace::TraceRecord&) {}
  /// A record without a sample (label or objects only) — eval needs label changes.
  virtual void on_record(const recognize::Engine&, const trace::TraceRecord&) {}
  /// A commit: from a `commit` line (`event` empty), or a grasp/release event (`commit`
  /// empty when the intention was uncertain and nothing was committed).
  virtual void on_commit(const recognize::Engine&, const trace::TraceRecord&,
                         const std::optional<trace::EventKind>& /*event*/,
                         const std::optional<recognize::CommitResult>& /*commit*/) {}
  virtual void on_end(const recognize::Engine&) {}
  /// Polled after each record: true stops the run early (explain --at).
  virtual bool done() const { return false; }
};

struct TraceRunOptions {
  double max_gap = 0.5;
  /// Called every few hundred records (streaming output); false stops (broken pipe).
  std::function<bool()> flush;
};

/// Returns an exit code: 0, or 2 with `err` holding "PATH:LINE:COL: error: ..." lines.
/// `engine` is left in the state the trace ended (or stopped) in.
int run_trace(recognize::Engine& engine, const std::string& path, const TraceRunOptions& run,
              TraceListener& listener, std::string& err);

}  // namespace mdesc::cli
