#pragma once
// Semantic checks of parsed domains and problems (docs/lint.md): declarations,
// references, motion clauses and hygiene. Produces diagnostics only; never prints.

#include <memory>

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

/// A file parsed and checked, and the model its domain was checked with: null when the file
/// holds no domain or the error limit stopped the parser first. The model views the domain in
/// `parsed`, which must outlive it.
struct CheckedFile {
  syntax::ParsedFile parsed;
  std::unique_ptr<const DomainModel> model;
};

/// parse_file, then check_domain_model when the file holds a domain (and the error limit is not
/// reached): the same findings in the same order. A large domain is checked on a second
/// thread while the parser reads its actions, when every declaration comes before the first
/// action (the usual order; otherwise the check runs after parsing); either way the model the
/// check resolved is handed back, for the later stages to read.
/// `checked_beside`, if given, tells whether the check ran beside the parser.
CheckedFile parse_and_check_model(const source::SourceManager& sm, source::FileId file,
                                  diag::DiagnosticEngine& diags, const CheckOptions& options = {},
                                  bool* checked_beside = nullptr);
/// parse_and_check_model for a caller that needs the file only.
syntax::ParsedFile parse_and_check(const source::SourceManager& sm, source::FileId file,
                                   diag::DiagnosticEngine& diags, const CheckOptions& options = {},
                                   bool* checked_beside = nullptr);

/// Checks a problem against its (already checked) domain: objects of unknown types, facts with
/// unknown predicates/objects or wrong arity, goal references.
bool check_problem(const source::SourceManager& sm, const syntax::Domain& domain,
                   const syntax::Problem& problem, diag::DiagnosticEngine& diags,
                   const CheckOptions& options = {});
/// The same against the model the domain's check resolved (check_domain_model's), which is
/// then not built again.
bool check_problem(const source::SourceManager& sm, const DomainModel& model,
                   const syntax::Problem& problem, diag::DiagnosticEngine& diags,
                   const CheckOptions& options = {});

}  // namespace mdesc::sema
