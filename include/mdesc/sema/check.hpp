#pragma once
// Semantic checks of parsed domains and problems (language.md section 3): declarations,
// references, motion clauses and hygiene. Produces diagnostics only; never prints.

#include "mdesc/diag/diagnostic.hpp"
#include "mdesc/source/source.hpp"
#include "mdesc/syntax/ast.hpp"

namespace mdesc::sema {

/// At most this many did-you-mean suggestions per check run: each compares the unknown name
/// with every declared one, so thousands of the same typo would otherwise be quadratic. The
/// diagnostics themselves are all reported; only the suggestions stop.
inline constexpr std::size_t kSuggestionBudget = 64;

struct CheckOptions {
  bool hygiene = true;  ///< unused declarations, contradictory preconditions, ...
};

/// Checks a domain. Diagnostics go to `diags`; returns true when no error was reported.
bool check_domain(const source::SourceManager& sm, const syntax::Domain& domain,
                  diag::DiagnosticEngine& diags, const CheckOptions& options = {});

/// Checks a problem against its (already checked) domain: objects of unknown types, facts with
/// unknown predicates/objects or wrong arity, goal references.
bool check_problem(const source::SourceManager& sm, const syntax::Domain& domain,
                   const syntax::Problem& problem, diag::DiagnosticEngine& diags,
                   const CheckOptions& options = {});

}  // namespace mdesc::sema
