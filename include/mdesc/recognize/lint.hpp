#pragma once
// The checks of `mdesc lint DOMAIN [PROBLEM|WORLD|TRACE]...` over the files as given: the
// domain parsed and checked, then each file after it in its turn (a problem or a world against
// the domain, a trace against the world before it), and the fix-its applied on request. The
// domain's model is resolved once, by its check, and every later check reads that one. The
// caller reads nothing itself and prints the diagnostics as it likes.
//
// Example:
// ```
// std::optional<std::string> stdin_text;
// auto run = recognize::lint_files({"kitchen.pddl", "w.world.json"}, {}, stdin_text);
// if (!run) return fail(run.error());  // a file unreadable, or of the wrong kind
// std::cerr << diag::render_text(*run->sm, run->engine->diagnostics());
// ```

#include <functional>
#include <iosfwd>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "mdesc/diag/diagnostic.hpp"
#include "mdesc/diag/expected.hpp"
#include "mdesc/source/source.hpp"
#include "mdesc/syntax/ast.hpp"

namespace mdesc::recognize {

/// Parse + check of every input once.
struct LintRun {
  std::unique_ptr<source::SourceManager> sm = std::make_unique<source::SourceManager>();
  std::unique_ptr<diag::DiagnosticEngine> engine;
  std::vector<std::pair<std::string, source::FileId>> files;  ///< every input read, by path
  std::vector<syntax::ParsedFile> parsed;                     ///< the trees, kept with the run
};

/// Lints `paths` (the domain first; "-" is standard input). `stdin_text`, once set, is what
/// '-' holds: standard input is read once, and a --fix pass lints its fixed text again.
/// Fails (the command's exit 2) when a file cannot be read (MD0901) or is not of the kind its
/// place takes (MD0900: a world or problem where the domain belongs, a second domain); when
/// several fail, the first is the failure and the others are its notes.
diag::Expected<LintRun> lint_files(const std::vector<std::string>& paths,
                                   const diag::DiagOptions& diag_options,
                                   std::optional<std::string>& stdin_text);

/// Writes a fixed file, or says why it could not (MD0901).
using FixWriter = std::function<diag::Status(const std::string& path, const std::string& text)>;
/// The FixWriter of `mdesc lint --fix`: shell::write_file_atomically (the file keeps its mode,
/// owner and links; a reader never sees half of it).
diag::Status write_fixed_file(const std::string& path, const std::string& text);

/// Applies the fix-its of `run` to its files through `write` (standard input's into
/// `stdin_text`, which the caller prints); each edit is told on `log` ("mdesc: fixed ...").
/// Returns whether a file changed, or the failure of the first write that failed.
diag::Expected<bool> apply_fixes(const LintRun& run, const FixWriter& write, std::ostream& log,
                                 std::optional<std::string>& stdin_text);

/// lint_files, and with `fix` the fix-its applied and the files linted again while fixing
/// changes something (fix-its held back because they overlapped another get their turn on the
/// fixed text), a few passes at most in case two fixes disagree. The run returned reports
/// what is left; it fails as lint_files does, or when a fixed file could not be written.
diag::Expected<LintRun> lint_and_fix(const std::vector<std::string>& paths,
                                     const diag::DiagOptions& diag_options, bool fix,
                                     const FixWriter& write, std::ostream& log,
                                     std::optional<std::string>& stdin_text);

}  // namespace mdesc::recognize
