#include "mdesc/diag/render.hpp"
#include "mdesc/recognize/replay.hpp"
#include "mdesc/shell/safe_text.hpp"

namespace mdesc::recognize {

std::string render_replay_error(const ReplayError& error, bool color) {
  source::SourceManager sm;
  diag::DiagnosticEngine engine;
  // Not about a line (cannot open, no records): the message names the file, and it may hold
  // the trace's own bytes, so it is escaped like any other untrusted text.
  if (!error.report(engine, sm)) return shell::escape_unsafe(error.to_string());
  diag::TextOptions text;
  text.color = color;
  return diag::render_text(sm, engine.diagnostics(), text);
}

}  // namespace mdesc::recognize
