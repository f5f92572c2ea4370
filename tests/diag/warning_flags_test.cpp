// diag::apply_warning_flags, the -W flags of `mdesc lint`.
#include "mdesc/diag/warning_flags.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>

namespace mdesc::diag {
namespace {

TEST(DiagWarningFlags, NoAndErrorFillTheirLists) {
  DiagOptions o;
  std::ostringstream messages;
  EXPECT_TRUE(apply_warning_flags({"no-hygiene", "error=hygiene", "error"}, o, messages));
  EXPECT_EQ(o.disabled, std::vector<std::string>{"hygiene"});
  EXPECT_EQ(o.errors, std::vector<std::string>{"hygiene"});
  EXPECT_TRUE(o.warnings_as_errors);
  EXPECT_EQ(messages.str(), "");
}

TEST(DiagWarningFlags, AnUnknownFlagIsAnErrorAndTheOthersStillApply) {
  DiagOptions o;
  std::ostringstream messages;
  EXPECT_FALSE(apply_warning_flags({"bogus", "no-all"}, o, messages));
  EXPECT_NE(messages.str().find("mdesc: error: unknown -W flag 'bogus'"), std::string::npos);
  EXPECT_EQ(o.disabled, std::vector<std::string>{"all"});
}

TEST(DiagWarningFlags, AMisspelledNameGetsASuggestion) {
  DiagOptions o;
  std::ostringstream messages;
  EXPECT_FALSE(apply_warning_flags({"no-hygeine"}, o, messages));
  EXPECT_EQ(messages.str(),
            "mdesc: error: -W no-hygeine: no diagnostic or group is called 'hygeine'; did you mean "
            "'hygiene'? (see man mdesc-lint)\n");
  EXPECT_TRUE(o.disabled.empty());
}

TEST(DiagWarningFlags, SwitchingOffAnErrorIsAWarningThatItDoesNothing) {
  // A group whose every diagnostic is an error.
  std::string only_errors;
  for (const DiagInfo& d : all_diagnostics()) {
    bool all = true;
    for (const DiagInfo& e : all_diagnostics())
      if (e.group == d.group) all = all && e.default_severity == Severity::kError;
    if (all) only_errors = flag_name(d.id);
    if (all) break;
  }
  ASSERT_FALSE(only_errors.empty());
  DiagOptions o;
  std::ostringstream messages;
  EXPECT_TRUE(apply_warning_flags({"no-" + only_errors}, o, messages));
  EXPECT_NE(messages.str().find("mdesc: warning: -W no-" + only_errors + " has no effect"),
            std::string::npos);
}

TEST(DiagWarningFlags, EveryGroupAndNameCanBeNamed) {
  const auto names = warning_names();
  EXPECT_EQ(names.front(), "all");
  EXPECT_NE(std::find(names.begin(), names.end(), "hygiene"), names.end());
  for (const DiagInfo& d : all_diagnostics())
    EXPECT_NE(std::find(names.begin(), names.end(), flag_name(d.id)), names.end());
}

}  // namespace
}  // namespace mdesc::diag
