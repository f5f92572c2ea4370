#pragma once
// The one trace replay: applies a trace's records to a recognition engine in the order the
// trace format defines — within a record: objects, label, sample, event, commit — and tells a
// listener what happened. `score`, `eval`, `explain --trace`, `fit` and `live` (its replay
// input, and the same rules for its live events) all run it, so they agree sample for sample.
//
// Rules (docs/recognition.md, "State updates"):
// - An `objects` entry replaces an attribute from that record on; an unknown object or
//   attribute is an error naming the line.
// - A grasp/release event commits what the operator was doing (Engine::commit_event); when
//   nothing qualifies it is unresolved and nothing changes. One event commits at most one action.
// - A `commit` line applies that grounded action's effects; an action that is not applicable
//   in the current state is an error naming the line, and nothing is applied.
// - A gap is reported (Engine::after_gap()), never a reset.
//
// Example:
// ```
// recognize::Engine engine(task, model, {});
// MyListener listener;                       // a recognize::TraceListener
// auto outcome = recognize::replay_trace(engine, "run1.trace.ndjson", {}, listener);
// if (!outcome.ok()) report(outcome.error->to_string());
// ```

#include <functional>
#include <optional>
#include <string>

#include "mdesc/diag/diagnostic.hpp"
#include "mdesc/recognize/engine.hpp"
#include "mdesc/trace/reader.hpp"
#include "mdesc/trace/record.hpp"

namespace mdesc::recognize {

/// A record that that cannot be applied, or that a listener refuses: its kind (MD0703, MD0704) and
/// why, without the location.
struct RecordError {
  diag::DiagId id;
  std::string message;
};

/// Told what the replay did, record by record.
class TraceListener {
 public:
  virtual ~TraceListener() = default;
  /// After the engine folded in the record's sample (labels in `r` are already current).
  virtual void on_sample(const Engine&, const trace::TraceRecord&) {}
  /// A record without a sample (label or objects only) — eval needs label changes.
  virtual void on_record(const Engine&, const trace::TraceRecord&) {}
  /// A commit: from a `commit` line (`event` empty), or a grasp/release event (`commit`
  /// empty when nothing qualified and nothing was committed).
  virtual void on_commit(const Engine&, const trace::TraceRecord&,
                         const std::optional<trace::EventKind>& /*event*/,
                         const std::optional<CommitResult>& /*commit*/) {}
  virtual void on_end(const Engine&) {}
  /// Polled after each record: true stops the run early (explain --at).
  virtual bool done() const { return false; }
  /// With done(): the record just told of is wrong for this listener (eval: a label that
  /// names no action), so the replay stops with this as its error at the record's line.
  virtual std::optional<RecordError> failure() const { return std::nullopt; }
};

/// A replay error, located in its trace.
struct ReplayError {
  std::string file;        ///< as shown: the path, or "<stdin>"
  std::size_t line = 0;    ///< 1-based; 0 when not about a line
  std::size_t column = 0;  ///< 1-based; 0 when unknown
  std::string message;
  diag::DiagId id =
      diag::DiagId::TraceBadRecord;  ///< MD07xx; MD0901 for a trace that cannot be opened
  std::string text = {};  ///< the text of line `line` (empty when not about a line, or unknown)
  /// "FILE:LINE:COL: error: MESSAGE [MD0700]" (GCC style; the parts that are known).
  std::string to_string() const;
  /// Reports it through `engine` as a diagnostic at its line (trace::report_streamed);
  /// false, reporting nothing, when it is not about a line (the trace cannot be opened or
  /// holds no records): to_string() says those.
  bool report(diag::DiagnosticEngine& engine, source::SourceManager& sm) const;
};

/// `error` as text: a diagnostic at its line with the line and a caret, in the text
/// renderer's style ("PATH:LINE:COL: error: MESSAGE [MD0700]"), or, when it is not about a
/// line, "PATH: error: MESSAGE". Safe for a terminal: control characters are escaped.
std::string render_replay_error(const ReplayError& error, bool color);

/// Applies records one at a time: what replay_trace does per record, for callers that get
/// records from elsewhere (live mode's replay input and its operator events).
class Replay {
 public:
  Replay(Engine& engine, TraceListener& listener) : engine_(engine), listener_(listener) {}
  /// Applies one record. On an error nothing of the failing part is applied and the message
  /// says why (without the location: the caller knows the line).
  std::optional<RecordError> apply(const trace::TraceRecord& r);

 private:
  Engine& engine_;
  TraceListener& listener_;
};

struct ReplayOptions {
  double max_gap = 0.5;  ///< s: a longer pause between samples is a gap
  /// Called every few hundred records (streaming output); false stops (a broken pipe).
  std::function<bool()> flush;
};

struct ReplayOutcome {
  std::optional<ReplayError> error;  ///< set when the trace could not be replayed to its end
  bool stopped = false;              ///< flush() asked to stop
  std::optional<trace::TraceHeader> header;
  bool ok() const { return !error; }
};

/// Reads `path` ("-" = standard input) and replays every record into `engine`, which is left
/// in the state the trace ended (or stopped) in. An empty trace is an error.
ReplayOutcome replay_trace(Engine& engine, const std::string& path, const ReplayOptions& options,
                           TraceListener& listener);

/// A trace read into memory once, to be replayed many times (`mdesc fit`).
struct RecordedTrace {
  std::string path;   ///< as given ("-": standard input)
  std::string shown;  ///< the path as messages show it
  std::optional<trace::TraceHeader> header;
  std::vector<trace::TraceRecord> records;
};

/// Reads and validates every record of `path` (objects entries against `geometry`); the error
/// names the line. Memory grows with the trace: for fitting, not for streaming.
std::optional<ReplayError> read_trace(const std::string& path,
                                      const descriptor::GeometryStore& geometry, double max_gap,
                                      RecordedTrace& out);

/// Replays records read by read_trace: the same as replay_trace on the file.
ReplayOutcome replay_records(Engine& engine, const RecordedTrace& trace, TraceListener& listener);

}  // namespace mdesc::recognize
