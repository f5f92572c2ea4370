// Reads a domain with the installed libraries: parse, check, and say what it found.
// Usage: consumer DOMAIN.pddl   ->  "kitchen: 5 actions, 0 errors"

#include <iostream>

#include "mdesc/diag/diagnostic.hpp"
#include "mdesc/diag/render.hpp"
#include "mdesc/sema/check.hpp"
#include "mdesc/source/source.hpp"
#include "mdesc/syntax/parser.hpp"
#include "mdesc/world/symbols.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: consumer DOMAIN.pddl\n";
    return 2;
  }
  mdesc::source::SourceManager sm;
  mdesc::source::ReadResult r = sm.read_file(argv[1]);
  if (!r.ok()) {
    std::cerr << argv[1] << ": " << r.message << '\n';
    return 2;
  }
  mdesc::diag::DiagnosticEngine diags;
  mdesc::syntax::ParsedFile parsed = mdesc::syntax::parse_file(sm, r.file, diags);
  if (!parsed.domain) {
    std::cerr << mdesc::diag::render_text(sm, diags.diagnostics());
    return 1;
  }
  mdesc::sema::check_domain(sm, *parsed.domain, diags);
  const mdesc::world::DomainSymbols symbols(*parsed.domain);
  std::cout << parsed.domain->name.text() << ": " << parsed.domain->actions.size() << " actions, "
            << symbols.predicates().size() << " predicates, " << diags.error_count() << " errors\n";
  return diags.has_errors() ? 1 : 0;
}
