#pragma once
// Reading PDDL: bytes -> tokens -> s-expressions -> AST (ast.hpp). Iterative where input
// controls depth, so 200k nested parentheses cannot overflow the stack. Recovers after
// errors so that one pass reports every problem of a file; the paper's dialect
// (`not(p)`, bare lists, nested terms) is diagnosed with fix-its and repaired in the AST.

#include <string_view>

#include "mdesc/diag/diagnostic.hpp"
#include "mdesc/source/source.hpp"
#include "mdesc/syntax/ast.hpp"

namespace mdesc::syntax {

/// Told about a domain's sections while the parser builds it, so that later stages can
/// start on the first sections before the last is read. Called on the parsing thread.
class DomainObserver {
 public:
  virtual ~DomainObserver() = default;
  /// A section `keyword` (lower case, e.g. ":predicates") is next: nothing of it is in
  /// `domain` yet. Every section is announced before it touches `domain`, duplicates too.
  virtual void section_starts(const Domain& domain, std::string_view keyword) = 0;
  /// `domain.actions.back()` was just parsed.
  virtual void action_parsed(const Domain& domain) = 0;
  /// The file is read. `kept` is the domain parse_file returns, or null when the domain
  /// announced so far is about to be destroyed (the file turned out not to be a definition).
  virtual void parsing_ends(const Domain* kept) = 0;
};

/// Parses a file that holds one (define (domain ...)) or (define (problem ...)).
/// Errors go to `diags`; whatever could be recovered is returned.
ParsedFile parse_file(const source::SourceManager& sm, source::FileId file,
                      diag::DiagnosticEngine& diags, DomainObserver* observer = nullptr);

}  // namespace mdesc::syntax
