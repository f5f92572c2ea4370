#pragma once
// Semantic checks of parsed domains and problems (docs/lint.md): declarations,
// references, motion clauses and hygiene. Produces diagnostics only; never prints.

#include "mdesc/diag/diagnostic.hpp"
#include "mdesc/sema/domain_model.hpp"
#include "mdesc/source/source.hpp"
#include "mdesc/syntax/ast.hpp"

namespace mdesc::sema {

/// At most this many did-you-mean suggestions per check run: each compares the unknown name
/// with every declared one, so thousands of the same typo would otherwise be quadratic. The
/// diagnostics themselves are all reported; only the suggestions stop.
inline constexpr std::size_t kSuggestionBudget = 64;

struct CheckOptions {
  bool hygiene = true;  ///< unused declarations, contradictory preconditions, ...
  /// parse_and_check checks a domain beside the parser (on a second thread) from this size
  /// of file on; smaller files are not worth the thread.
  std::size_t parallel_from_bytes = 256 * 1024;
};

/// Checks a domain. Diagnostics go to `diags`; returns true when no error was reported.
bool check_domain(const source::SourceManager& sm, const syntax::Domain& domain,
                  diag::DiagnosticEngine& diags, const CheckOptions& options = {});
/// check_domain that hands back the model it checked with: the later stages (world, ground)
/// read the declarations as this check resolved them, rather than resolving them again.
DomainModel check_domain_model(const source::SourceManager& sm, const syntax::Domain& domain,
                               diag::DiagnosticEngine& diags, const CheckOptions& options = {});

/// parse_file, then check_domain when the file holds a domain (and the error limit is not
/// reached): the same findings in the same order. A large domain is checked on a second
/// thread while the parser reads its actions, when every declaration comes before the first
/// action (the usual order; otherwise the check runs after parsing).
/// `checked_beside`, if given, tells whether the check ran beside the parser.
syntax::ParsedFile parse_and_check(const source::SourceManager& sm, source::FileId file,
                                   diag::DiagnosticEngine& diags, const CheckOptions& options = {},
                                   bool* checked_beside = nullptr);

/// Checks a problem against its (already checked) domain: objects of unknown types, facts with
/// unknown predicates/objects or wrong arity, goal references.
bool check_problem(const source::SourceManager& sm, const syntax::Domain& domain,
                   const syntax::Problem& problem, diag::DiagnosticEngine& diags,
                   const CheckOptions& options = {});

}  // namespace mdesc::sema
