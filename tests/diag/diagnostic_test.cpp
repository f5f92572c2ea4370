#include "mdesc/diag/diagnostic.hpp"

#include <gtest/gtest.h>

#include <set>

namespace mdesc::diag {
namespace {

TEST(DiagnosticTable, CodesAreUniqueAndFormatted) {
  std::set<int> seen;
  for (const auto& d : all_diagnostics()) {
    EXPECT_TRUE(seen.insert(static_cast<int>(d.id)).second) << d.name;
    EXPECT_FALSE(d.summary.empty()) << d.name;
  }
  EXPECT_EQ(code_string(DiagId::UnbalancedOpen), "MD0001");
  EXPECT_EQ(find_diagnostic("md0001"), DiagId::UnbalancedOpen);
  EXPECT_EQ(find_diagnostic("unbalanced-open"), DiagId::UnbalancedOpen);
  EXPECT_FALSE(find_diagnostic("nope").has_value());
}

TEST(DiagnosticEngine, ErrorLimitDropsAndCounts) {
  DiagnosticEngine engine({{}, {}, false, 2});
  for (int i = 0; i < 5; ++i) engine.report(DiagId::UnexpectedToken, {}, "x");
  EXPECT_EQ(engine.diagnostics().size(), 2u);
  EXPECT_EQ(engine.dropped(), 3u);
  EXPECT_TRUE(engine.should_stop());
}

}  // namespace
}  // namespace mdesc::diag
