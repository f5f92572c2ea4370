// recognize::lint_files and lint_and_fix, the checks of `mdesc lint` over files as given.
#include "mdesc/recognize/lint.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <sstream>

#include "mdesc/sema/check.hpp"
#include "mdesc/sema/domain_model.hpp"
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

/// How many diagnostics of kind `id` the run reported.
std::size_t count(const LintRun& run, diag::DiagId id) {
  const auto& all = run.engine->diagnostics();
  return static_cast<std::size_t>(
      std::count_if(all.begin(), all.end(), [id](const auto& d) { return d.id == id; }));
}

TEST(RecognizeLint, ADomainAWorldAndATraceAreCheckedInTurn) {
  std::optional<std::string> stdin_text;
  const std::string trace = (source_dir() / "examples/kitchen/pick-sponge.trace.ndjson").string();
  auto run = lint_files({kDomain, kWorld, trace}, {}, stdin_text);
  ASSERT_TRUE(run) << run.error().message;
  EXPECT_EQ(run->files.size(), 3u);
  EXPECT_FALSE(run->engine->has_errors());
  EXPECT_FALSE(stdin_text);
}

// The domain's model is resolved once, by its check, and the world, applicability, problem
// and geometry checks all read that one: a check that built its own would count here.
TEST(RecognizeLint, EveryCheckReadsTheOneModelOfTheDomain) {
  std::optional<std::string> stdin_text;
  const std::string trace = (source_dir() / "examples/kitchen/pick-sponge.trace.ndjson").string();
  const std::string problem =
      (source_dir() / "tests/cli/lint-problem-geometry/problem.pddl").string();
  std::size_t before = sema::DomainModel::models_built();
  auto run = lint_files({kDomain, kWorld, trace, problem}, {}, stdin_text);
  ASSERT_TRUE(run) << run.error().message;
  EXPECT_EQ(sema::DomainModel::models_built() - before, 1u);
  // The checks ran: the problem's geometry (which reads the model) reported its findings.
  EXPECT_EQ(count(*run, diag::DiagId::WorldMissingAttribute), 1u);
  EXPECT_EQ(count(*run, diag::DiagId::WorldBadGeometry), 1u);

  // A world the domain's action can never be applicable in: the applicability check ran.
  const std::string clean = (source_dir() / "tests/cli/lint-clean/domain.pddl").string();
  const std::string empty = (source_dir() / "tests/cli/lint-world-json/world.json").string();
  before = sema::DomainModel::models_built();
  run = lint_files({clean, empty, empty}, {}, stdin_text);
  ASSERT_TRUE(run) << run.error().message;
  EXPECT_EQ(sema::DomainModel::models_built() - before, 1u);
  EXPECT_EQ(count(*run, diag::DiagId::ActionNeverApplicable), 2u);
}

// A domain large enough to be checked beside the parser hands that check's model on too.
TEST(RecognizeLint, ALargeDomainCheckedBesideTheParserIsResolvedOnce) {
  const fs::path dir = scratch();
  std::string text =
      "(define (domain big)\n  (:requirements :strips :typing)\n  (:types block)\n"
      "  (:predicates (clear ?b - block) (held ?b - block))\n";
  constexpr int kActions = 2500;
  for (int a = 0; a < kActions; ++a)
    text += fmt::format(
        "  (:action take{}\n    :parameters (?b - block)\n    :precondition (clear ?b)\n"
        "    :effect (and (held ?b) (not (clear ?b))))\n",
        a);
  text += ")\n";
  ASSERT_GT(text.size(), sema::CheckOptions{}.parallel_from_bytes);
  const fs::path domain = dir / "big.pddl";
  testing::write_text(domain, text);
  const std::string empty = (source_dir() / "tests/cli/lint-world-json/world.json").string();
  std::optional<std::string> stdin_text;
  const std::size_t before = sema::DomainModel::models_built();
  auto run = lint_files({domain.string(), empty}, {}, stdin_text);
  ASSERT_TRUE(run) << run.error().message;
  EXPECT_EQ(sema::DomainModel::models_built() - before, 1u);
  // Every action is found by the model handed on, and none can apply without objects.
  EXPECT_EQ(count(*run, diag::DiagId::ActionNeverApplicable), std::size_t{kActions});
  fs::remove_all(dir);
}

TEST(RecognizeLint, TheDomainMustComeFirst) {
  std::optional<std::string> stdin_text;
  auto run = lint_files({kWorld, kDomain}, {}, stdin_text);
  ASSERT_FALSE(run);
  EXPECT_EQ(run.error().id, diag::DiagId::BadOptionValue);
  EXPECT_EQ(run.error().message,
            fmt::format("'{}' holds a JSON world, not a domain: give the domain first", kWorld));
  const std::string problem =
      (source_dir() / "tests/cli/lint-problem-as-domain/problem.pddl").string();
  run = lint_files({problem}, {}, stdin_text);
  ASSERT_FALSE(run);
  EXPECT_EQ(run.error().id, diag::DiagId::BadOptionValue);
  EXPECT_EQ(run.error().message,
            fmt::format("'{}' holds a problem, not a domain: give the domain first", problem));
  run = lint_files({kDomain, kDomain}, {}, stdin_text);
  ASSERT_FALSE(run);
  EXPECT_EQ(run.error().id, diag::DiagId::BadOptionValue);
  EXPECT_EQ(
      run.error().message,
      fmt::format("'{}' holds a domain: lint takes one domain, then problems or worlds", kDomain));
}

TEST(RecognizeLint, AFileThatCannotBeReadIsFatal) {
  std::optional<std::string> stdin_text;
  const auto run = lint_files({kDomain, "/nonexistent/w.json"}, {}, stdin_text);
  ASSERT_FALSE(run);
  EXPECT_EQ(run.error().id, diag::DiagId::FileUnavailable);
  EXPECT_EQ(run.error().message.rfind("cannot read '/nonexistent/w.json': ", 0), 0u)
      << run.error().message;
  EXPECT_TRUE(run.error().notes.empty());
}

TEST(RecognizeLint, EveryFailureIsToldTheFirstWithTheOthersAsNotes) {
  std::optional<std::string> stdin_text;
  const auto run =
      lint_files({kDomain, "/nonexistent/a.json", "/nonexistent/b.json"}, {}, stdin_text);
  ASSERT_FALSE(run);
  EXPECT_EQ(run.error().id, diag::DiagId::FileUnavailable);
  EXPECT_EQ(run.error().message.rfind("cannot read '/nonexistent/a.json': ", 0), 0u);
  ASSERT_EQ(run.error().notes.size(), 1u);
  EXPECT_EQ(run.error().notes[0].message.rfind("cannot read '/nonexistent/b.json': ", 0), 0u);
}

TEST(RecognizeLint, FixesAreWrittenThroughTheWriterAndLintedAgain) {
  const fs::path dir = scratch();
  const fs::path domain = dir / "domain.pddl";
  fs::copy_file(source_dir() / "tests/cli/lint-fix/workdir/domain.pddl", domain);
  std::map<std::string, std::string> written;
  const FixWriter write = [&](const std::string& path, const std::string& text) {
    written[path] = text;
    return write_fixed_file(path, text);
  };
  std::optional<std::string> stdin_text;
  std::ostringstream log;
  auto run = lint_and_fix({domain.string()}, {}, true, write, log, stdin_text);
  ASSERT_TRUE(run) << run.error().message;
  ASSERT_EQ(written.count(domain.string()), 1u);
  EXPECT_EQ(*testing::read_text(domain),
            *testing::read_text(source_dir() / "tests/cli/lint-fix/workdir.expected/domain.pddl"));
  EXPECT_NE(log.str().find("mdesc: fixed "), std::string::npos);
  // What is left is linted on the fixed text: no fix-it remains to apply.
  std::ostringstream again;
  const diag::Expected<bool> changed = apply_fixes(*run, write, again, stdin_text);
  ASSERT_TRUE(changed);
  EXPECT_FALSE(*changed);
  fs::remove_all(dir);
}

TEST(RecognizeLint, AWriteThatFailsStopsTheFixes) {
  const fs::path dir = scratch();
  const fs::path domain = dir / "domain.pddl";
  fs::copy_file(source_dir() / "tests/cli/lint-fix/workdir/domain.pddl", domain);
  std::optional<std::string> stdin_text;
  std::ostringstream log;
  const auto run = lint_and_fix(
      {domain.string()}, {}, true,
      [](const std::string&, const std::string&) -> diag::Status {
        return diag::failure(diag::DiagId::FileUnavailable, "disk full");
      },
      log, stdin_text);
  ASSERT_FALSE(run);
  EXPECT_EQ(run.error().id, diag::DiagId::FileUnavailable);
  EXPECT_EQ(run.error().message, "disk full");
  EXPECT_EQ(log.str(), "");
  fs::remove_all(dir);
}

TEST(RecognizeLint, TheFixWriterSaysWhyAFileCannotBeWritten) {
  const fs::path dir = scratch();
  const diag::Status s = write_fixed_file(dir.string(), "x");
  ASSERT_FALSE(s);
  EXPECT_EQ(s.error().id, diag::DiagId::FileUnavailable);
  EXPECT_EQ(s.error().message, fmt::format("cannot write '{}': it is a directory", dir.string()));
  EXPECT_TRUE(write_fixed_file((dir / "f.pddl").string(), "x"));
  EXPECT_EQ(*testing::read_text(dir / "f.pddl"), "x");
  fs::remove_all(dir);
}

}  // namespace
}  // namespace mdesc::recognize
