// `mdesc init` with the real binary: the starter files lint clean, ground, score, are in the
// canonical layout, and are never overwritten.

#include <gtest/gtest.h>

#include <filesystem>

#include "support/files.hpp"
#include "support/paths.hpp"
#include "support/process.hpp"

namespace mdesc::testing {
namespace {

namespace fs = std::filesystem;

ProcessResult mdesc(const std::vector<std::string>& args, const fs::path& cwd) {
  std::vector<std::string> argv{mdesc_binary().string()};
  argv.insert(argv.end(), args.begin(), args.end());
  ProcessOptions o;
  o.cwd = cwd;
  o.env = {{"NO_COLOR", "1"}, {"TERM", "dumb"}};
  return run_process(argv, o);
}

TEST(InitCli, StarterFilesLintGroundAndScore) {
  const fs::path dir = fs::temp_directory_path() / "mdesc-init-test";
  fs::remove_all(dir);
  const ProcessResult init = mdesc({"init", (dir / "task").string()}, fs::temp_directory_path());
  ASSERT_EQ(init.exit_code, 0) << init.err;
  const fs::path task = dir / "task";
  for (const char* name : {"starter.pddl", "starter.world.json", "starter.trace.ndjson"})
    EXPECT_TRUE(fs::is_regular_file(task / name)) << name;

  const ProcessResult lint = mdesc({"lint", "starter.pddl", "starter.world.json"}, task);
  EXPECT_EQ(lint.exit_code, 0) << lint.err;
  EXPECT_EQ(lint.err, "") << "the starter files should lint without a warning";
  const ProcessResult fmt = mdesc({"fmt", "--check", "starter.pddl"}, task);
  EXPECT_EQ(fmt.exit_code, 0) << fmt.out << fmt.err;
  const ProcessResult ground = mdesc({"ground", "starter.pddl", "starter.world.json"}, task);
  EXPECT_EQ(ground.exit_code, 0) << ground.err;
  EXPECT_NE(ground.out.find("(pick block1 table1 arm)"), std::string::npos) << ground.out;
  const ProcessResult score =
      mdesc({"score", "starter.pddl", "starter.world.json", "starter.trace.ndjson"}, task);
  EXPECT_EQ(score.exit_code, 0) << score.err;
  EXPECT_NE(score.out.find("pick block1 table1 arm"), std::string::npos) << score.out;

  // A second init changes nothing and names every file that is in the way.
  const auto before = read_text(task / "starter.pddl");
  const ProcessResult again = mdesc({"init", "."}, task);
  EXPECT_EQ(again.exit_code, 2);
  for (const char* name : {"starter.pddl", "starter.world.json", "starter.trace.ndjson"})
    EXPECT_NE(again.err.find(name), std::string::npos) << again.err;
  EXPECT_EQ(read_text(task / "starter.pddl"), before);
  fs::remove_all(dir);
}

TEST(FmtCli, StandardInputToStandardOutput) {
  ProcessOptions o;
  o.stdin_text = "(define (domain d) (:predicates (p)) (:action a :parameters () :effect (p)))";
  const ProcessResult r = run_process({mdesc_binary().string(), "fmt", "-"}, o);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out,
            "(define (domain d)\n"
            "  (:predicates (p))\n"
            "\n"
            "  (:action a\n"
            "    :parameters ()\n"
            "    :effect (p)))\n");
}

}  // namespace
}  // namespace mdesc::testing
