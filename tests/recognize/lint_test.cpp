// recognize::lint_files and lint_and_fix, the checks of `mdesc lint` over files as given.
#include "mdesc/recognize/lint.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <map>
#include <sstream>

#include "support/files.hpp"
#include "support/paths.hpp"

namespace mdesc::recognize {
namespace {

namespace fs = std::filesystem;
using testing::source_dir;

const std::string kDomain = (source_dir() / "domains/kitchen.pddl").string();
const std::string kWorld = (source_dir() / "examples/kitchen/kitchen.world.json").string();

/// A fresh directory for the test's files.
fs::path scratch() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  fs::path dir = fs::temp_directory_path() /
                 ("mdesc-lint-" + std::string(info->name()) + "-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

TEST(RecognizeLint, ADomainAWorldAndATraceAreCheckedInTurn) {
  std::optional<std::string> stdin_text;
  const std::string trace = (source_dir() / "examples/kitchen/pick-sponge.trace.ndjson").string();
  LintRun run = lint_files({kDomain, kWorld, trace}, {}, stdin_text);
  EXPECT_EQ(run.fatal, "");
  EXPECT_EQ(run.files.size(), 3u);
  EXPECT_FALSE(run.engine->has_errors());
  EXPECT_FALSE(stdin_text);
}

TEST(RecognizeLint, TheDomainMustComeFirst) {
  std::optional<std::string> stdin_text;
  LintRun run = lint_files({kWorld, kDomain}, {}, stdin_text);
  EXPECT_NE(run.fatal.find("holds a JSON world, not a domain: give the domain first"),
            std::string::npos)
      << run.fatal;
  run = lint_files({kDomain, kDomain}, {}, stdin_text);
  EXPECT_NE(run.fatal.find("holds a domain: lint takes one domain"), std::string::npos);
}

TEST(RecognizeLint, AFileThatCannotBeReadIsFatal) {
  std::optional<std::string> stdin_text;
  const LintRun run = lint_files({kDomain, "/nonexistent/w.json"}, {}, stdin_text);
  EXPECT_EQ(run.fatal.rfind("mdesc: error: cannot read '/nonexistent/w.json': ", 0), 0u);
}

TEST(RecognizeLint, FixesAreWrittenThroughTheWriterAndLintedAgain) {
  const fs::path dir = scratch();
  const fs::path domain = dir / "domain.pddl";
  fs::copy_file(source_dir() / "tests/cli/lint-fix/workdir/domain.pddl", domain);
  std::map<std::string, std::string> written;
  const FixWriter write = [&](const std::string& path, const std::string& text) {
    written[path] = text;
    testing::write_text(path, text);
    return std::string();
  };
  std::optional<std::string> stdin_text;
  std::ostringstream log;
  std::string failure;
  LintRun run = lint_and_fix({domain.string()}, {}, true, write, log, failure, stdin_text);
  EXPECT_EQ(failure, "");
  ASSERT_EQ(written.count(domain.string()), 1u);
  EXPECT_EQ(*testing::read_text(domain),
            *testing::read_text(source_dir() / "tests/cli/lint-fix/workdir.expected/domain.pddl"));
  EXPECT_NE(log.str().find("mdesc: fixed "), std::string::npos);
  // What is left is linted on the fixed text: no fix-it remains to apply.
  std::ostringstream again;
  EXPECT_FALSE(apply_fixes(run, write, again, failure, stdin_text));
  fs::remove_all(dir);
}

TEST(RecognizeLint, AWriteThatFailsStopsTheFixes) {
  const fs::path dir = scratch();
  const fs::path domain = dir / "domain.pddl";
  fs::copy_file(source_dir() / "tests/cli/lint-fix/workdir/domain.pddl", domain);
  std::optional<std::string> stdin_text;
  std::ostringstream log;
  std::string failure;
  lint_and_fix(
      {domain.string()}, {}, true,
      [](const std::string&, const std::string&) { return std::string("disk full"); }, log, failure,
      stdin_text);
  EXPECT_EQ(failure, "disk full");
  EXPECT_EQ(log.str(), "");
  fs::remove_all(dir);
}

}  // namespace
}  // namespace mdesc::recognize
