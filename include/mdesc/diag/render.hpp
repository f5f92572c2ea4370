#pragma once
// Renderers: turn collected diagnostics into text (GCC/Clang style), JSON or SARIF 2.1.0.
// Producers only record byte ranges; line and column numbers are computed here and nowhere
// else. Every renderer returns a string and never prints: the CLI decides where it goes.
//
// Example (what `mdesc lint` does with the text renderer):
//
//   mdesc::diag::TextOptions opts;
//   opts.color = use_color(...);
//   err << mdesc::diag::render_text(sm, engine.diagnostics(), opts);
//   err << mdesc::diag::summary_line(engine.error_count(), engine.warning_count());
//
// produces
//
//   domains/x.pddl:41:31: error: '?frame' is not a parameter of action 'stir' [MD0301]
//      41 |   :motion (rotate-around ?p ?frame)
//         |                             ^~~~~~
//   note: parameters of 'stir' are ?l ?p ?m
//   1 error generated.

#include <cstddef>
#include <span>
#include <string>

#include "mdesc/diag/diagnostic.hpp"
#include "mdesc/source/source.hpp"

namespace mdesc::diag {

/// Options of the text renderer.
struct TextOptions {
  bool color = false;             ///< ANSI colours (bold, red error, magenta warning, cyan note)
  unsigned tab_width = 8;         ///< tabs in source lines expand to this tab stop
  unsigned max_line_width = 160;  ///< longer source lines are shown as a window around the caret
};

/// One diagnostic in GCC/Clang style: `file:line:col: error: message [MD0042]`, the source
/// line with a caret under the primary range, labels, fix-its (the line as it reads after
/// the fix) and notes. Ends with a newline.
std::string render_text(const source::SourceManager& sm, const Diagnostic& diagnostic,
                        const TextOptions& options = {});
/// Every diagnostic in order.
std::string render_text(const source::SourceManager& sm, std::span<const Diagnostic> diagnostics,
                        const TextOptions& options = {});

/// "3 errors and 1 warning generated.\n"; empty when both counts are zero.
std::string summary_line(std::size_t errors, std::size_t warnings);

/// JSON document (schema in man/mdesc-lint.1, "JSON OUTPUT"):
/// `{"version":1, "diagnostics":[...], "summary":{"errors","warnings","dropped"}}`.
/// Each diagnostic has code, name, group, severity, message, file, begin, end (each
/// `{"line","column","offset"}`; line/column 1-based, column in bytes, end exclusive),
/// labels, notes and fixits. Keys are emitted in a fixed order; output ends with a newline.
std::string render_json(const source::SourceManager& sm, std::span<const Diagnostic> diagnostics,
                        std::size_t dropped = 0);

/// Identifies the producing tool in SARIF output.
struct SarifOptions {
  std::string tool_version;     ///< e.g. "0.1.0"; omitted when empty
  std::string information_uri;  ///< omitted when empty
};

/// SARIF 2.1.0 log with one run: tool.driver lists every rule of diagnostics.def, results
/// carry ruleId/ruleIndex/level/message/locations, labels become relatedLocations, fix-its
/// become fixes. Columns are Unicode code points (run.columnKind). Ends with a newline.
std::string render_sarif(const source::SourceManager& sm, std::span<const Diagnostic> diagnostics,
                         const SarifOptions& options = {});

}  // namespace mdesc::diag
