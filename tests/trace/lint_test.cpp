// trace::lint_trace, a trace checked whole as `mdesc lint DOMAIN WORLD TRACE` checks it.
#include "mdesc/trace/lint.hpp"

#include <gtest/gtest.h>

#include <string>

namespace mdesc::trace {
namespace {

const char* kHeader = "{\"mdesc_trace\":1,\"period\":0.01}\n";

/// A trace of `n` samples `dt` apart at position (x, 0, 0.4).
std::string samples(int n, double dt, double x) {
  std::string s = kHeader;
  for (int i = 0; i < n; ++i)
    s += "{\"t\":" + std::to_string(i * dt) + ",\"position\":[" + std::to_string(x) +
         ",0,0.4],\"linear\":[0,0,0]}\n";
  return s;
}

std::vector<diag::Diagnostic> lint(const std::string& text, std::string_view path = "a.ndjson") {
  source::SourceManager sm;
  const source::FileId f = sm.add_buffer(std::string(path), text);
  diag::DiagnosticEngine engine;
  lint_trace(sm, f, path, nullptr, engine);
  return engine.diagnostics();
}

TEST(TraceLint, ATraceIsKnownByItsNameOrItsHeader) {
  EXPECT_TRUE(is_trace("run.NDJSON", ""));
  EXPECT_TRUE(is_trace("run.jsonl", ""));
  EXPECT_TRUE(is_trace("run.csv", ""));
  EXPECT_TRUE(is_trace("-", kHeader));
  EXPECT_FALSE(is_trace("-", "(define (domain d))"));
  EXPECT_FALSE(is_trace("w.json", "{\"domain\": \"kitchen\"}\n{\"mdesc_trace\":1}"));
  EXPECT_TRUE(has_extension("A.JSON", ".json"));
  EXPECT_FALSE(has_extension("json", ".json"));
}

TEST(TraceLint, APlausibleTraceHasNoFindings) { EXPECT_TRUE(lint(samples(20, 0.01, 0.3)).empty()); }

TEST(TraceLint, PositionsInCentimetresAreReportedOnceWithTheirCount) {
  const auto d = lint(samples(10, 0.01, 30));
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].id, diag::DiagId::TraceOutOfReach);
  EXPECT_NE(d[0].message.find("at 10 of the trace's 10 samples"), std::string::npos)
      << d[0].message;
  ASSERT_FALSE(d[0].notes.empty());
  EXPECT_NE(d[0].notes[0].message.find("centimetres"), std::string::npos);
}

TEST(TraceLint, TimesInMillisecondsAreAnImplausiblePeriod) {
  const auto d = lint(samples(10, 10, 0.3));
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].id, diag::DiagId::TraceImplausiblePeriod);
  ASSERT_FALSE(d[0].notes.empty());
  EXPECT_NE(d[0].notes[0].message.find("milliseconds"), std::string::npos);
}

TEST(TraceLint, EveryBadLineIsReported) {
  std::string text = samples(3, 0.01, 0.3);
  text += "{\"t\":1,\"position\":\"x\"}\n{\"t\":2,\"lable\":null}\n";
  const auto d = lint(text);
  ASSERT_EQ(d.size(), 2u);
  EXPECT_EQ(d[0].id, diag::DiagId::TraceBadRecord);
  EXPECT_EQ(d[1].id, diag::DiagId::TraceBadRecord);
}

}  // namespace
}  // namespace mdesc::trace
