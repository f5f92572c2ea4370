#pragma once
// Inline diagnostic expectations, after clang's VerifyDiagnosticConsumer. A test input states
// in its own comments what mdesc must report:
//
//   ; expect: error@+1 {{not a parameter}}          the next line has an error containing the text
//   (:action a :parameters (?x) :effect (p ?y))
//   ; expect: warning@-2 {{unused}}                 two lines up
//   (p ?x) ; expect: error {{unknown predicate}}    this line
//   ; expect: note@+1 {{declared here}}             a label or located note
//   ; expect: error@+1:12 {{...}}                   also the (byte) column of the range start
//   (p ?x) ; expect: error:4 {{...}}                this line, column 4
//   ; expect: error[MD0301]@+1 {{...}}              also the code
//   ; expect: error@7 {{...}}                       absolute line 7
//   ; expect: error@* {{...}}                       any line, or no location at all
//   ; expect-no-diagnostics                         a file that must stay clean
//
// Labels and notes count as `note`; a note without a location sits on its diagnostic's line
// and carries its code. Text matches as a substring. Every diagnostic must be expected and
// every expectation met. A directive that cannot be read is itself a failure, so a typo
// cannot silently turn a check off.

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "mdesc/diag/diagnostic.hpp"
#include "mdesc/source/source.hpp"

namespace mdesc::testing {

struct Expectation {
  source::FileId file = source::kNoFile;
  std::uint32_t written_at = 0;       ///< line of the directive
  std::optional<std::uint32_t> line;  ///< nullopt: `@*`
  std::optional<std::uint32_t> column;
  diag::Severity kind = diag::Severity::kError;
  std::optional<diag::DiagId> code;
  std::string text;
};

struct Expectations {
  std::vector<Expectation> items;
  std::vector<std::string> problems;  ///< malformed directives, "file:line: ..."
  bool no_diagnostics = false;        ///< `expect-no-diagnostics` seen in some file
};

/// Reads every directive of `file`.
Expectations parse_expectations(const source::SourceManager& sm, source::FileId file);

/// Reads the directives of `files` and checks `diagnostics` against them. Returns an empty
/// string on success, else a report listing what was expected but not seen and what was
/// seen but not expected, followed by every diagnostic as the text renderer shows it.
std::string verify_diagnostics(const source::SourceManager& sm,
                               std::span<const source::FileId> files,
                               std::span<const diag::Diagnostic> diagnostics);

}  // namespace mdesc::testing
