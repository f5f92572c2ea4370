// `mdesc lint` behaviour that golden files cannot pin down: SARIF structure (its rule list
// grows with diagnostics.def), --fix writing files atomically, and every bundled trace fitting
// its world.

#include <gtest/gtest-spi.h>
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "support/files.hpp"
#include "support/paths.hpp"
#include "support/process.hpp"
#include "support/sarif.hpp"

namespace mdesc::testing {
namespace {

namespace fs = std::filesystem;

ProcessResult mdesc(std::vector<std::string> args, const fs::path& cwd = source_dir()) {
  args.insert(args.begin(), mdesc_binary().string());
  ProcessOptions o;
  o.cwd = cwd;
  o.env = {{"NO_COLOR", "1"}, {"TERM", "dumb"}};
  return run_process(args, o);
}

TEST(LintSarif, OutputIsValidSarifWithOneResultPerDiagnostic) {
  ProcessResult r = mdesc({"lint", "--format", "sarif", "tests/cli/lint-caret/domain.pddl"});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_EQ(r.err, "");
  ASSERT_TRUE(nlohmann::json::accept(r.out)) << r.out;
  auto log = nlohmann::json::parse(r.out);
  expect_valid_sarif(log);
  const auto& results = log["runs"][0]["results"];
  ASSERT_EQ(results.size(), 4u) << r.out;
  EXPECT_EQ(results[0]["ruleId"], "MD0008");
  EXPECT_EQ(results[0]["locations"][0]["physicalLocation"]["artifactLocation"]["uri"],
            "tests/cli/lint-caret/domain.pddl");
  EXPECT_EQ(results[0]["locations"][0]["physicalLocation"]["region"]["startLine"], 3);
  EXPECT_EQ(
      results[0]["fixes"][0]["artifactChanges"][0]["replacements"][0]["insertedContent"]["text"],
      ":typing");
  EXPECT_FALSE(log["runs"][0]["tool"]["driver"]["version"].get<std::string>().empty());
}

TEST(LintSarif, CleanInputGivesAnEmptyResultList) {
  ProcessResult r = mdesc({"lint", "--format", "sarif", "tests/cli/lint-clean/domain.pddl"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  auto log = nlohmann::json::parse(r.out);
  expect_valid_sarif(log);
  EXPECT_TRUE(log["runs"][0]["results"].empty());
}

TEST(LintSarif, TheStructureCheckRejectsBrokenLogs) {
  auto bad =
      nlohmann::json::parse(R"({"version": "2.1.0", "runs": [{"tool": {"driver": {"name": "x"}},
      "results": [{"message": {"text": "m"}, "level": "fatal",
                   "locations": [{"physicalLocation": {"artifactLocation": {},
                     "region": {"startLine": 1, "startColumn": 1, "endLine": 1, "endColumn": 1}}}]}]}]})");
  EXPECT_NONFATAL_FAILURE(expect_valid_sarif(bad), "level");
  bad["runs"][0]["results"][0]["level"] = "error";
  bad["runs"][0]["results"][0]["locations"][0]["physicalLocation"]["region"]["startLine"] = 0;
  EXPECT_NONFATAL_FAILURE(expect_valid_sarif(bad), "startLine");
}

/// A scratch copy of a golden input, removed afterwards.
class FixTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("mdesc-fix-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    fs::copy_file(source_dir() / "tests/cli/lint-fix/workdir/domain.pddl", dir_ / "domain.pddl");
  }
  void TearDown() override {
    std::error_code ec;
    fs::permissions(dir_, fs::perms::owner_all, fs::perm_options::add, ec);
    fs::remove_all(dir_, ec);
  }
  std::vector<std::string> entries() const {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir_))
      names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
  }
  fs::path dir_;
};

TEST_F(FixTest, KeepsPermissionsFollowsSymlinksAndLeavesNoTemporaryFile) {
  fs::permissions(dir_ / "domain.pddl",
                  fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
  fs::create_symlink("domain.pddl", dir_ / "link.pddl");
  ProcessResult r = mdesc({"lint", "--fix", "link.pddl"}, dir_);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("mdesc: fixed link.pddl:3:50: replaced ':typng' with ':typing'"),
            std::string::npos)
      << r.err;
  EXPECT_TRUE(fs::is_symlink(dir_ / "link.pddl"));
  EXPECT_EQ(fs::status(dir_ / "domain.pddl").permissions() & fs::perms::all,
            fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
  EXPECT_EQ(read_text(dir_ / "domain.pddl"),
            read_text(source_dir() / "tests/cli/lint-fix/workdir.expected/domain.pddl"));
  EXPECT_EQ(entries(), (std::vector<std::string>{"domain.pddl", "link.pddl"}));
  // A second run finds nothing left to fix (a warning without fix-it remains).
  ProcessResult again = mdesc({"lint", "--fix", "domain.pddl"}, dir_);
  EXPECT_EQ(again.exit_code, 0);
  EXPECT_EQ(again.err.find("fixed"), std::string::npos) << again.err;
  EXPECT_NE(again.err.find("1 warning generated."), std::string::npos) << again.err;
}

TEST_F(FixTest, AnUnwritableDirectoryLeavesTheFileUntouched) {
  if (::geteuid() == 0) GTEST_SKIP() << "root writes into read-only directories";
  auto before = read_text(dir_ / "domain.pddl");
  fs::permissions(dir_, fs::perms::owner_read | fs::perms::owner_exec);
  ProcessResult r = mdesc({"lint", "--fix", "domain.pddl"}, dir_);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("mdesc: error: cannot create a temporary file beside 'domain.pddl'"),
            std::string::npos)
      << r.err;
  fs::permissions(dir_, fs::perms::owner_all);
  EXPECT_EQ(read_text(dir_ / "domain.pddl"), before);
  EXPECT_EQ(entries(), (std::vector<std::string>{"domain.pddl"}));
}

// The real binary on the IPC corpus, as a user runs it: every domain that Fast Downward's
// translator accepts, alone and with each of its problems, lints without an error (exit 0,
// no "error:" line); and the pairs it rejects are not silently accepted either.
/// Every trace bundled with the examples, linted with the kitchen domain and the world its
/// header names, reports nothing: no read error, no hand far outside reach, no odd period.
TEST(LintTrace, BundledTracesFitTheirWorlds) {
  std::size_t traces = 0;
  for (const auto& e : fs::recursive_directory_iterator(source_dir() / "examples")) {
    const std::string name = e.path().filename().string();
    if (name.find(".trace.") == std::string::npos) continue;
    std::ifstream in(e.path());
    std::string header;
    std::getline(in, header);
    std::string world = (source_dir() / "examples/kitchen/kitchen.world.json").string();
    if (nlohmann::json::accept(header)) {
      const auto h = nlohmann::json::parse(header);
      if (h.contains("world")) world = (e.path().parent_path() / h["world"]).string();
    }
    ProcessResult r = mdesc({"lint", "domains/kitchen.pddl", world, e.path().string()});
    EXPECT_EQ(r.exit_code, 0) << e.path() << "\n" << r.err;
    EXPECT_EQ(r.err, "") << e.path();
    ++traces;
  }
  EXPECT_GT(traces, 0u);
}

/// A trace checked against a world: an update of an object the world lacks is an error at
/// its line, and a hand in millimetres one warning with the count and the unit.
TEST(LintTrace, ObjectsAndReachAreCheckedAgainstTheWorld) {
  const fs::path dir = fs::temp_directory_path() / ("mdesc-trace-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path trace = dir / "run.trace.ndjson";
  std::ofstream(trace) << R"({"t":0,"position":[0.3,0,0.4],"linear":[0,0,0]}
{"t":0.01,"position":[300,0,400],"linear":[0,0,0]}
{"t":0.02,"position":[301,0,400],"linear":[0,0,0]}
{"t":0.02,"objects":{"cup9":{"axis":{"line":[[0.5,0,0],[0.5,0,0.1]]}}}}
{"t":0.03,"objects":{"sponge1":{"rim":{"point":[0.5,0,0]}}}}
)";
  ProcessResult r = mdesc(
      {"lint", "domains/kitchen.pddl", "examples/kitchen/kitchen.world.json", trace.string()});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("run.trace.ndjson:4:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("the world has no object \"cup9\" [MD0700]"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("sponge1 has no attribute \"rim\""), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("run.trace.ndjson:2:1: warning:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("at 2 of the trace's 3 samples, first here [MD0701]"), std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("looks like millimetres"), std::string::npos) << r.err;
  // Without the world, the objects are not checked (nothing to check them against).
  r = mdesc({"lint", "domains/kitchen.pddl", trace.string()});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err.find("MD0700"), std::string::npos) << r.err;
  fs::remove_all(dir);
}

TEST(LintCorpus, FastDownwardAcceptedDomainsAndProblemsHaveNoError) {
  auto corpus = ipc_corpus();
  if (!corpus) GTEST_SKIP() << "MDESC_SHARED_DIR is not set or has no corpus/ipc";
  std::ifstream tsv(*corpus / "fd-translator-reference.tsv");
  ASSERT_TRUE(tsv) << "no fd-translator-reference.tsv in " << corpus->string();
  std::string line;
  std::getline(tsv, line);  // header: domain problem exit ...
  std::set<std::string> domains_checked;
  std::size_t problems = 0, rejected = 0;
  while (std::getline(tsv, line)) {
    std::istringstream row(line);
    std::string domain, problem, fd_exit;
    if (!std::getline(row, domain, '\t') || !std::getline(row, problem, '\t')) continue;
    std::getline(row, fd_exit, '\t');
    std::vector<std::vector<std::string>> runs{{"lint", domain, problem}};
    if (domains_checked.insert(domain).second) runs.push_back({"lint", domain});
    for (const auto& args : runs) {
      ProcessResult r = mdesc(args, *corpus);
      if (fd_exit != "0") {
        EXPECT_EQ(r.exit_code, 1) << domain << " " << problem << ": Fast Downward rejects it";
        continue;
      }
      EXPECT_EQ(r.exit_code, 0) << args.back() << "\n" << r.err;
      EXPECT_EQ(r.err.find("error:"), std::string::npos) << args.back() << "\n" << r.err;
    }
    (fd_exit == "0" ? problems : rejected) += 1;
  }
  EXPECT_GE(problems, 90u);
  EXPECT_GE(domains_checked.size(), 35u);
  std::cout << "[ corpus   ] " << domains_checked.size() << " domain files, " << problems
            << " accepted and " << rejected << " rejected (domain, problem) pairs\n";
}

}  // namespace
}  // namespace mdesc::testing
