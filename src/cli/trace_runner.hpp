#pragma once
// The CLI's side of the trace replay (recognize/replay.hpp): runs it and maps its outcome to
// an exit code and GCC-style error lines.

#include <functional>
#include <string>

#include "mdesc/recognize/replay.hpp"
#include "session.hpp"

namespace mdesc::cli {

using TraceListener = recognize::TraceListener;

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
