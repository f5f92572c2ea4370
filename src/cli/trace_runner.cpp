#include "trace_runner.hpp"

#include "mdesc/diag/render.hpp"
#include "safe_text.hpp"

namespace mdesc::cli {

std::string render_replay_error(const recognize::ReplayError& error, bool color) {
  source::SourceManager sm;
  diag::DiagnosticEngine engine;
  // Not about a line (cannot open, no records): the message names the file.
  if (!error.report(engine, sm)) return escape_unsafe(error.to_string());
  diag::TextOptions text;
  text.color = color;
  return diag::render_text(sm, engine.diagnostics(), text);
}

int run_trace(recognize::Engine& engine, const std::string& path, const TraceRunOptions& run,
              TraceListener& listener, std::string& err) {
  recognize::ReplayOptions ro;
  ro.max_gap = run.max_gap;
  ro.flush = run.flush;
  const recognize::ReplayOutcome out = recognize::replay_trace(engine, path, ro, listener);
  if (!out.error) return kExitOk;
  err += render_replay_error(*out.error, run.color);
  return kExitInput;
}

}  // namespace mdesc::cli
