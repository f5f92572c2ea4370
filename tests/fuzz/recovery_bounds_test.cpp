// What fuzz_pddl found in the layout-guided recovery from a missing or extra ')'
// (src/syntax/sexpr.cpp): two recoveries that undid each other forever, and runs of unmatched
// ')' that made one recovery per ')', each reading the span again and reporting the same ')'
// again (14,538 diagnostics, 13 MB of JSON, for 1,292 bytes). The inputs are in
// tests/fuzz/regressions/fuzz_pddl/; here the parser must report each place once.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <optional>
#include <set>
#include <string>
#include <utility>

#include "mdesc/diag/diagnostic.hpp"
#include "mdesc/source/source.hpp"
#include "mdesc/syntax/parser.hpp"
#include "support/files.hpp"
#include "support/paths.hpp"

namespace mdesc::testing {
namespace {

void expect_each_place_reported_once(const std::string& name) {
  SCOPED_TRACE(name);
  const std::optional<std::string> text =
      read_text(source_dir() / "tests/fuzz/regressions/fuzz_pddl" / name);
  ASSERT_TRUE(text);
  source::SourceManager sm;
  diag::DiagnosticEngine diags;
  (void)syntax::parse_file(sm, sm.add_buffer("domain.pddl", *text), diags);
  std::set<std::pair<diag::DiagId, std::uint32_t>> seen;
  for (const diag::Diagnostic& d : diags.diagnostics())
    EXPECT_TRUE(seen.insert({d.id, d.range.begin}).second)
        << "reported twice at offset " << d.range.begin << ": " << d.message;
  // At most one finding per ')' and a few besides.
  const auto closes = static_cast<std::size_t>(std::count(text->begin(), text->end(), ')'));
  EXPECT_LE(diags.diagnostics().size(), closes + 16);
}

TEST(FuzzFindings, RecoveriesThatUndoEachOtherEnd) {
  expect_each_place_reported_once("layout-recovery-alternating-at-the-end.pddl");
}

TEST(FuzzFindings, ARunOfUnmatchedClosesIsReportedOncePerClose) {
  expect_each_place_reported_once("unmatched-close-runs-recovered-once.pddl");
}

}  // namespace
}  // namespace mdesc::testing
