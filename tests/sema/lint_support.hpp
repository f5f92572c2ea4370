#pragma once
// Parses and checks PDDL text or files the way `mdesc lint` does, for the sema tests.

#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "mdesc/diag/diagnostic.hpp"
#include "mdesc/sema/check.hpp"
#include "mdesc/source/source.hpp"
#include "mdesc/syntax/parser.hpp"

namespace mdesc::testing {

struct Linted {
  source::SourceManager sm;
  diag::DiagnosticEngine diags;
  syntax::ParsedFile domain;
  std::vector<syntax::ParsedFile> problems;
  std::size_t parse_errors = 0;  ///< errors reported by the parser (before sema ran)

  /// "LINE:COL MD0203 message" per diagnostic, in report order.
  std::string dump() const {
    std::ostringstream os;
    for (const auto& d : diags.diagnostics()) {
      auto lc = sm.line_col(d.range.start());
      os << lc.line << ":" << lc.column << " " << diag::code_string(d.id) << " " << d.message
         << "\n";
    }
    return os.str();
  }
  std::vector<diag::DiagId> ids() const {
    std::vector<diag::DiagId> out;
    for (const auto& d : diags.diagnostics()) out.push_back(d.id);
    return out;
  }
  std::size_t count(diag::DiagId id) const {
    std::size_t n = 0;
    for (const auto& d : diags.diagnostics()) n += d.id == id;
    return n;
  }
  /// The first diagnostic of kind `id`, or null.
  const diag::Diagnostic* find(diag::DiagId id) const {
    for (const auto& d : diags.diagnostics())
      if (d.id == id) return &d;
    return nullptr;
  }
  std::string text(source::SourceRange r) const { return std::string(sm.text(r)); }
  unsigned line(const diag::Diagnostic& d) const { return sm.line_col(d.range.start()).line; }
};

/// Adds the domain (and problems) as buffers or reads them from disk, parses and checks.
inline std::unique_ptr<Linted> lint_files(const std::vector<std::string>& paths, bool from_disk,
                                          const sema::CheckOptions& options = {}) {
  auto l = std::make_unique<Linted>();
  for (std::size_t i = 0; i < paths.size(); ++i) {
    source::FileId id = 0;
    if (from_disk) {
      auto r = l->sm.read_file(paths[i]);
      if (!r.ok()) return l;
      id = r.file;
    } else {
      id = l->sm.add_buffer(i == 0 ? "domain.pddl" : "problem.pddl", paths[i]);
    }
    auto parsed = syntax::parse_file(l->sm, id, l->diags);
    if (i == 0)
      l->domain = std::move(parsed);
    else
      l->problems.push_back(std::move(parsed));
  }
  l->parse_errors = l->diags.error_count();
  if (!l->domain.domain) return l;
  sema::check_domain(l->sm, *l->domain.domain, l->diags, options);
  for (const auto& p : l->problems)
    if (p.problem) sema::check_problem(l->sm, *l->domain.domain, *p.problem, l->diags, options);
  return l;
}

inline std::unique_ptr<Linted> lint(const std::string& domain, const std::string& problem = "",
                                    const sema::CheckOptions& options = {}) {
  std::vector<std::string> texts{domain};
  if (!problem.empty()) texts.push_back(problem);
  return lint_files(texts, false, options);
}

}  // namespace mdesc::testing
