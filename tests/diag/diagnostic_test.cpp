#include "mdesc/diag/diagnostic.hpp"

#include <gtest/gtest.h>

#include <set>
#include <string>
#include <vector>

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

TEST(DiagnosticEngine, AbsorbAppendsInOrderAndAppliesItsOwnLimit) {
  const DiagOptions limited{{}, {}, false, 3};
  DiagnosticEngine main(limited), other(limited);
  main.report(DiagId::UnexpectedToken, {}, "main 1");
  other.report(DiagId::UnusedParameter, {}, "other warning");
  other.report(DiagId::UnexpectedToken, {}, "other 1");
  other.report(DiagId::UnexpectedToken, {}, "other 2");
  other.report(DiagId::UnexpectedToken, {}, "other 3");  // over other's own limit
  main.absorb(std::move(other));
  std::vector<std::string> messages;
  for (const auto& d : main.diagnostics()) messages.push_back(d.message);
  EXPECT_EQ(messages, (std::vector<std::string>{"main 1", "other warning", "other 1", "other 2"}));
  EXPECT_EQ(main.error_count(), 3u);
  EXPECT_EQ(main.warning_count(), 1u);
  EXPECT_EQ(main.dropped(), 1u) << "other's dropped error counts; none of main's own dropped";
  EXPECT_TRUE(main.should_stop());
  EXPECT_TRUE(other.diagnostics().empty());
  main.absorb(DiagnosticEngine(limited));  // nothing to add
  EXPECT_EQ(main.diagnostics().size(), 4u);
  DiagnosticEngine full(limited), extra(limited);
  for (int i = 0; i < 3; ++i) full.report(DiagId::UnexpectedToken, {}, "f");
  extra.report(DiagId::UnexpectedToken, {}, "e");
  full.absorb(std::move(extra));
  EXPECT_EQ(full.diagnostics().size(), 3u) << "this engine's limit drops what it absorbs too";
  EXPECT_EQ(full.dropped(), 1u);
}

}  // namespace
}  // namespace mdesc::diag
