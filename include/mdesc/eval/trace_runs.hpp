#pragma once
// The traces of `score` and `eval` replayed on -j threads, each trace's output text, error
// text and exit status handed to the caller in trace order, so that what is printed never
// depends on -j. The caller prints; nothing here does.
//
// Example:
// ```
// eval::score_traces({{"a.trace.ndjson", &task}}, options,
//                    [&](std::string_view out, std::string_view err, int code) {
//                      std::cout << out; std::cerr << err; status = std::max(status, code);
//                      return static_cast<bool>(std::cout);
//                    });
// ```

#include <cstddef>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "mdesc/eval/plot.hpp"
#include "mdesc/eval/report.hpp"
#include "mdesc/eval/score_output.hpp"
#include "mdesc/recognize/load.hpp"
#include "mdesc/recognize/replay.hpp"

namespace mdesc::eval {

/// A trace's exit status when it cannot be replayed: mdesc's "usage or input error".
inline constexpr int kTraceInputError = 2;

/// A trace and the task it is replayed against (the world its header names, or WORLD).
struct TraceJob {
  std::string path;  ///< "-": standard input
  const recognize::LoadedTask* task = nullptr;
};

/// Told, in trace order, a trace's output text, its error text (diagnostics rendered by
/// recognize::render_replay_error, safe for a terminal) and its exit status (0, or
/// kTraceInputError). When traces run one at a time a trace's output comes in pieces as it is
/// made, with no error and status 0, before its end. False: start no further trace (a broken
/// pipe).
using TraceEmit = std::function<bool(std::string_view out, std::string_view err, int code)>;

struct ScoreRunOptions {
  ScoreOutputOptions shown;
  std::size_t csv_columns = 0;  ///< score_csv_columns(), for --format csv
  recognize::EngineOptions engine;
  unsigned jobs = 1;
  bool color = false;            ///< colour the diagnostics
  Timeline* timeline = nullptr;  ///< --plot: the (one) trace's timeline is recorded here
};

/// `mdesc score`: every trace's ranked actions (ScoreWriter; traces named when there are
/// several), handed to `emit` in order.
void score_traces(const std::vector<TraceJob>& traces, const ScoreRunOptions& options,
                  const TraceEmit& emit);

struct EvalRunOptions {
  unsigned jobs = 1;
  bool color = false;            ///< colour the diagnostics
  Timeline* timeline = nullptr;  ///< --plot of one trace: its first run's timeline
  /// run_ordered's progress: the number of traces finished.
  std::function<void(std::size_t)> progress;
};

/// `mdesc eval`: every run over every trace, a run after a failed one skipped. Once all have
/// finished, each trace's errors and status go to `emit` in order (with no output text); the
/// metrics are returned, one TraceResult per trace. Standard input can be replayed once: as a
/// trace of more than one run it fails after the first with MD0900 (BadOptionValue).
std::vector<TraceResult> evaluate_traces(const std::vector<TraceJob>& traces,
                                         const std::vector<RunConfig>& runs,
                                         const EvalRunOptions& options, const TraceEmit& emit);

}  // namespace mdesc::eval
