#pragma once
// Reading PDDL: bytes -> tokens -> s-expressions -> AST (ast.hpp). Iterative where input
// controls depth, so 200k nested parentheses cannot overflow the stack. Recovers after
// errors so that one pass reports every problem of a file; the paper's dialect
// (`not(p)`, bare lists, nested terms) is diagnosed with fix-its and repaired in the AST.

#include "mdesc/diag/diagnostic.hpp"
#include "mdesc/source/source.hpp"
#include "mdesc/syntax/ast.hpp"

namespace mdesc::syntax {

/// Parses a file that holds one (define (domain ...)) or (define (problem ...)).
/// Errors go to `diags`; whatever could be recovered is returned.
ParsedFile parse_file(const source::SourceManager& sm, source::FileId file,
                      diag::DiagnosticEngine& diags);

}  // namespace mdesc::syntax
