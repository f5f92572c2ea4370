#pragma once
// Trace problems as diagnostics (MD07xx), the one way every subcommand reports them: `lint`
// on a trace it holds whole, and score, eval, explain --trace and fit on a trace they stream
// (which is not kept: the offending line's text is, as an excerpt of the source manager, so
// that the text renderer shows it under a caret with its real line number).
//
// Example:
// ```
// if (reader->next(r) == trace::ReadStatus::kError)
//   trace::report_streamed(engine, sm, "run1.trace.ndjson", reader->error());
// err << diag::render_text(sm, engine.diagnostics());
// ```
//
// prints
//
//   run1.trace.ndjson:7:24: error: "t" must be a number [MD0700]
//       7 | {"t": 0.3, "position": "x"}
//         |            ^~~~~~~~~~~~~~~~

#include <string>

#include "mdesc/diag/diagnostic.hpp"
#include "mdesc/source/source.hpp"
#include "mdesc/trace/reader.hpp"

namespace mdesc::trace {

/// Reports `problem` at its line (and column) of `file`: the whole trace, or an excerpt that
/// holds the line (SourceManager::add_excerpt).
diag::Diagnostic& report(diag::DiagnosticEngine& engine, const source::SourceManager& sm,
                         source::FileId file, const TraceProblem& problem);
/// For a trace that is streamed: adds `line_text` (the text of the problem's line) to `sm` as
/// an excerpt of `shown` (the path, or "<stdin>") and reports `problem` there (a TraceProblem,
/// reader.hpp).
diag::Diagnostic& report_streamed(diag::DiagnosticEngine& engine, source::SourceManager& sm,
                                  const std::string& shown, const TraceProblem& problem,
                                  std::string line_text);
/// The same for a problem of the reader, which carries its line's text.
diag::Diagnostic& report_streamed(diag::DiagnosticEngine& engine, source::SourceManager& sm,
                                  const std::string& shown, const TraceProblem& problem);

}  // namespace mdesc::trace
