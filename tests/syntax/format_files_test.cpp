// `mdesc fmt`'s file handling (mdesc/syntax/format_files.hpp): every file laid out when all
// parse, none when one has a syntax error, and an unreadable file named.

#include "mdesc/syntax/format_files.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "support/files.hpp"
#include "support/scratch.hpp"

namespace mdesc::syntax {
namespace {

namespace fs = std::filesystem;

class SyntaxFormatFiles : public ::testing::Test {
 protected:
  std::string file(const std::string& name, const std::string& text) {
    EXPECT_TRUE(testing::write_text(dir_ / name, text));
    return (dir_ / name).string();
  }
  testing::ScratchFolder scratch_{"mdesc-format-files"};
  const fs::path& dir_ = scratch_.path;
};

constexpr const char* kMessy =
    "(define (domain d) (:predicates (p)) (:action a :parameters () :effect (p)))";

TEST_F(SyntaxFormatFiles, EveryFileIsLaidOutAndSaysWhetherItChanges) {
  source::SourceManager sm;
  const std::string messy = file("messy.pddl", kMessy);
  const FormatFilesResult first = format_files({messy}, sm);
  ASSERT_EQ(first.files.size(), 1u);
  EXPECT_TRUE(first.files[0].changes);
  EXPECT_EQ(first.files[0].path, messy);
  const std::string tidy = file("tidy.pddl", first.files[0].text);

  source::SourceManager sm2;
  const FormatFilesResult r = format_files({messy, tidy}, sm2);
  EXPECT_EQ(r.unreadable, "");
  EXPECT_TRUE(r.broken.empty());
  ASSERT_EQ(r.files.size(), 2u);
  EXPECT_TRUE(r.files[0].changes);
  EXPECT_FALSE(r.files[1].changes);
  EXPECT_EQ(r.files[0].text, r.files[1].text);
}

TEST_F(SyntaxFormatFiles, ASyntaxErrorInOneFileFormatsNone) {
  source::SourceManager sm;
  const std::string good = file("good.pddl", kMessy);
  const std::string bad = file("bad.pddl", "(define (domain d) (:predicates (p)");
  const FormatFilesResult r = format_files({good, bad}, sm);
  EXPECT_TRUE(r.files.empty());
  ASSERT_EQ(r.broken.size(), 1u);
  EXPECT_EQ(r.broken[0], bad);
  ASSERT_FALSE(r.errors.empty());
  for (const diag::Diagnostic& d : r.errors) EXPECT_EQ(d.severity, diag::Severity::kError);
}

TEST_F(SyntaxFormatFiles, AnUnreadableFileIsNamedAndNothingIsFormatted) {
  source::SourceManager sm;
  const std::string good = file("good.pddl", kMessy);
  const std::string missing = (dir_ / "missing.pddl").string();
  const FormatFilesResult r = format_files({good, missing}, sm);
  EXPECT_EQ(r.unreadable.rfind("cannot read '" + missing + "': ", 0), 0u) << r.unreadable;
  EXPECT_TRUE(r.files.empty());
  EXPECT_TRUE(r.broken.empty());
}

}  // namespace
}  // namespace mdesc::syntax
