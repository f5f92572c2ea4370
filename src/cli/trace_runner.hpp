#pragma once
// The CLI's side of the trace replay (recognize/replay.hpp): runs it and maps its outcome to
// an exit code and diagnostics rendered as `lint` renders them (MD07xx, source line, caret).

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
  /// Colour the diagnostics (the text is then for Io::err_raw; it is safe either way).
  bool color = false;
};

using recognize::render_replay_error;

/// Returns an exit code: 0, or 2 with render_replay_error's text appended to `err`.
/// `engine` is left in the state the trace ended (or stopped) in.
int run_trace(recognize::Engine& engine, const std::string& path, const TraceRunOptions& run,
              TraceListener& listener, std::string& err);

}  // namespace mdesc::cli
