// ThreadSanitizer driver for the lint front end (scripts/tsan.sh builds and runs it): every
// file given is linted three times with the check beside the parser and compared, finding by
// finding, with the one-thread path. Exit 1 on a difference; TSan exits on a race.
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "mdesc/diag/render.hpp"
#include "mdesc/sema/check.hpp"
#include "mdesc/syntax/parser.hpp"
using namespace mdesc;  // NOLINT: a test driver

namespace {
std::string json(const std::string& text, bool beside_wanted, bool* beside) {
  source::SourceManager sm;
  diag::DiagnosticEngine diags;
  auto f = sm.add_buffer("d.pddl", text);
  if (beside_wanted) {
    sema::CheckOptions o;
    o.parallel_from_bytes = 0;  // beside the parser whatever the size
    const syntax::ParsedFile parsed = sema::parse_and_check(sm, f, diags, o, beside);
    return diag::render_json(sm, diags.diagnostics());
  }
  const syntax::ParsedFile parsed = syntax::parse_file(sm, f, diags);
  if (parsed.domain) sema::check_domain(sm, *parsed.domain, diags);
  return diag::render_json(sm, diags.diagnostics());
}
}  // namespace

int main(int argc, char** argv) {
  int bad = 0, beside_count = 0;
  for (int i = 1; i < argc; ++i) {
    std::ifstream in(argv[i]);
    std::stringstream ss;
    ss << in.rdbuf();
    const std::string t = ss.str();
    for (int rep = 0; rep < 3; ++rep) {
      bool beside = false;
      std::string a = json(t, false, nullptr), b = json(t, true, &beside);
      beside_count += beside;
      if (a != b) {
        std::printf("different findings: %s\n", argv[i]);
        ++bad;
      }
    }
  }
  std::printf("files %d beside %d bad %d\n", argc - 1, beside_count, bad);
  return bad != 0;
}
