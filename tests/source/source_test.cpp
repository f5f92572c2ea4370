#include "mdesc/source/source.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

namespace mdesc::source {
namespace {

TEST(SourceManager, LineColumnIsOneBasedAndCountsBytes) {
  SourceManager sm;
  FileId f = sm.add_buffer("a.pddl", "ab\ncd\r\nef");
  EXPECT_EQ(sm.line_col({f, 0}).line, 1u);
  EXPECT_EQ(sm.line_col({f, 0}).column, 1u);
  EXPECT_EQ(sm.line_col({f, 4}).line, 2u);
  EXPECT_EQ(sm.line_col({f, 4}).column, 2u);
  EXPECT_EQ(sm.line_col({f, 8}).line, 3u);
  EXPECT_EQ(sm.line_text(f, 2), "cd");  // CRLF stripped
  EXPECT_EQ(sm.line_text(f, 3), "ef");
  EXPECT_EQ(sm.line_text(f, 4), "");
}

TEST(SourceManager, ExcerptCountsLinesFromItsFirstLine) {
  SourceManager sm;
  FileId f = sm.add_excerpt("big.trace.ndjson", "{\"t\": 1}\n{\"t\": x}", 41);
  EXPECT_EQ(sm.name(f), "big.trace.ndjson");
  EXPECT_EQ(sm.line_col({f, 0}).line, 41u);
  EXPECT_EQ(sm.line_col({f, 0}).column, 1u);
  EXPECT_EQ(sm.line_col({f, 15}).line, 42u);  // the 'x'
  EXPECT_EQ(sm.line_col({f, 15}).column, 7u);
  EXPECT_EQ(sm.line_text(f, 41), "{\"t\": 1}");
  EXPECT_EQ(sm.line_text(f, 42), "{\"t\": x}");
  EXPECT_EQ(sm.line_text(f, 1), "");  // lines before the excerpt are not there
  EXPECT_EQ(sm.line_text(f, 43), "");
  const SourceRange r = line_range(sm, f, 42, 7);
  EXPECT_EQ(r.begin, 15u);
  EXPECT_EQ(r.end, 17u);
  EXPECT_EQ(sm.text(r), "x}");
  EXPECT_EQ(line_range(sm, f, 99).begin, 0u);  // a line it lacks: its start, not garbage
}

TEST(SourceManager, ReadFileReportsMissingAndDirectories) {
  SourceManager sm;
  auto missing = sm.read_file("/nonexistent/mdesc/file.pddl");
  EXPECT_FALSE(missing.ok());
  EXPECT_EQ(missing.error, ReadError::kNotFound);
  auto dir = sm.read_file("/tmp");
  EXPECT_EQ(dir.error, ReadError::kIsDirectory);
}

TEST(SourceManager, ClosedStandardInputIsAReadErrorNotAnException) {
  // Found by tests/badinput (`mdesc lint - <&-`): std::cin threw std::ios_failure.
  const int saved = ::dup(0);
  ASSERT_GE(saved, 0);
  ::close(0);
  SourceManager sm;
  ReadResult r;
  EXPECT_NO_THROW(r = sm.read_file("-"));
  ::dup2(saved, 0);
  ::close(saved);
  EXPECT_EQ(r.error, ReadError::kIo);
  EXPECT_EQ(r.message, "standard input is closed");
}

TEST(SourceRange, JoinCoversBoth) {
  SourceRange a{1, 5, 7}, b{1, 2, 3};
  auto j = join(a, b);
  EXPECT_EQ(j.begin, 2u);
  EXPECT_EQ(j.end, 7u);
}

}  // namespace
}  // namespace mdesc::source
