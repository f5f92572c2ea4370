// The option table every subcommand shares (issue 14, item 4): choices are words (in the help,
// in the completions, and nothing else accepted), one name means one thing, `-o FILE` writes
// every result whole or not at all, and score's CSV has one header and its commits.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "support/files.hpp"
#include "support/paths.hpp"
#include "support/process.hpp"

namespace mdesc::testing {
namespace {

namespace fs = std::filesystem;

ProcessResult mdesc(std::vector<std::string> args) {
  args.insert(args.begin(), mdesc_binary().string());
  ProcessOptions options;
  options.cwd = source_dir();
  options.env = {{"NO_COLOR", "1"}, {"TERM", "dumb"}};
  return run_process(args, options);
}

const std::string kDomain = "domains/kitchen.pddl";
const std::string kWorld = "examples/kitchen/kitchen.world.json";
const std::string kTrace = "examples/kitchen/pick-sponge.trace.ndjson";
const std::string kStudy = "examples/kitchen/study/pick-place-bottle-op1.trace.ndjson";

fs::path scratch(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("mdesc-options-test-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir / name;
}

TEST(OptionTable, ChoicesShowTheirWordsAndTakeNothingElse) {
  // Every option with a fixed set of words, in every subcommand that has it.
  const std::vector<std::vector<std::string>> choices = {
      {"score", "--format"},   {"score", "--color"},    {"eval", "--format"},
      {"eval", "--color"},     {"explain", "--format"}, {"explain", "--color"},
      {"ground", "--format"},  {"ground", "--color"},   {"lint", "--format"},
      {"lint", "--color"},     {"fit", "--objective"},  {"fit", "--color"},
      {"simulate", "--color"}, {"live", "--format"},    {"live", "--color"}};
  for (const auto& c : choices) {
    const ProcessResult help = mdesc({c[0], "--help"});
    EXPECT_EQ(help.exit_code, 0) << c[0];
    // CLI11's enum transformer shows "{csv->2,ndjson->1,text->0}"; a word list has no arrow.
    EXPECT_EQ(help.out.find("->"), std::string::npos) << c[0] << " --help:\n" << help.out;
    // The enum's number is not one of the words.
    const ProcessResult r = mdesc({c[0], c[1], "2", kDomain, kWorld, kTrace});
    EXPECT_EQ(r.exit_code, 2) << c[0] << ' ' << c[1] << " 2\n" << r.out << r.err;
    EXPECT_NE(r.err.find(c[1]), std::string::npos) << r.err;
  }
  // Any case of a word is taken.
  const ProcessResult upper = mdesc({"ground", kDomain, kWorld, "--format", "CSV"});
  EXPECT_EQ(upper.exit_code, 0) << upper.err;
  EXPECT_EQ(upper.out.rfind("action,arguments\n", 0), 0u) << upper.out;
}

TEST(OptionTable, ColorColoursTheDiagnosticsOfEverySubcommandThatLoadsATask) {
  const fs::path world = scratch("broken.world.json");
  { std::ofstream(world) << "{\"domain\": \"kitchen\", \"objects\": [}\n"; }
  const std::string w = world.string();
  const std::vector<std::vector<std::string>> commands = {
      {"score", kDomain, w, kTrace},
      {"eval", kDomain, w, kStudy},
      {"fit", kDomain, w, kStudy},
      {"explain", kDomain, w, "pick sponge1 table1 jaco"},
      {"simulate", kDomain, w, "--action", "pick sponge1 table1 jaco"},
      {"ground", kDomain, w},
      {"live", kDomain, w},
  };
  for (const auto& command : commands) {
    for (const char* when : {"always", "never"}) {
      std::vector<std::string> args = command;
      args.insert(args.end(), {"--color", when});
      const ProcessResult r = mdesc(args);
      EXPECT_EQ(r.exit_code, 2) << command[0];
      EXPECT_NE(r.err.find("MD0600"), std::string::npos) << command[0] << ": " << r.err;
      EXPECT_EQ(r.err.find("\033[") != std::string::npos, std::string(when) == "always")
          << command[0] << " --color " << when << ": " << r.err;
    }
  }
}

TEST(OptionTable, ACountIsNeverNegative) {
  const ProcessResult r = mdesc({"score", kDomain, kWorld, kTrace, "--top", "-1"});
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.err.find("--top"), std::string::npos) << r.err;
}

TEST(OptionTable, OneNameMeansOneThing) {
  // Speeds at full deflection are --linear-scale (m/s) and --angular-scale (rad/s) in both
  // simulate and live; the device's own units are live's --device-full-scale.
  const ProcessResult simulate = mdesc({"simulate", "--help"});
  EXPECT_NE(simulate.out.find("--linear-scale"), std::string::npos);
  EXPECT_NE(simulate.out.find("--angular-scale"), std::string::npos);
  EXPECT_EQ(simulate.out.find("--full-scale"), std::string::npos);
  const ProcessResult live = mdesc({"live", "--help"});
  EXPECT_NE(live.out.find("--linear-scale"), std::string::npos);
  EXPECT_NE(live.out.find("--device-full-scale"), std::string::npos);
  EXPECT_EQ(live.out.find(" --full-scale"), std::string::npos);
  // --action is a grounded action ("pick cup1 table1 jaco"); ground filters by --schema.
  const ProcessResult ground = mdesc({"ground", "--help"});
  EXPECT_NE(ground.out.find("--schema"), std::string::npos);
  EXPECT_EQ(ground.out.find("--action"), std::string::npos);
  const ProcessResult picks = mdesc({"ground", kDomain, kWorld, "--schema", "pick", "--count"});
  EXPECT_EQ(picks.exit_code, 0) << picks.err;
  EXPECT_EQ(picks.out, "3\n");
}

TEST(OutputOption, EveryResultGoesWholeToTheFileOrNotAtAll) {
  const std::vector<std::vector<std::string>> commands = {
      {"score", kDomain, kWorld, kTrace},
      {"score", kDomain, kWorld, kTrace, "--format", "csv"},
      {"ground", kDomain, kWorld},
      {"lint", kDomain, "--format", "sarif"},
      {"schema", "world"},
      {"eval", kDomain, kWorld, kStudy, "--format", "json"},
      {"explain", kDomain, kWorld, "pick sponge1 table1 jaco", "--trace", kTrace, "--at", "2"},
  };
  for (const auto& command : commands) {
    const ProcessResult plain = mdesc(command);
    ASSERT_EQ(plain.exit_code, 0) << command[0] << ": " << plain.err;
    const fs::path file = scratch(command[0] + ".out");
    fs::remove(file);
    std::vector<std::string> to_file = command;
    to_file.insert(to_file.end(), {"-o", file.string()});
    const ProcessResult r = mdesc(to_file);
    EXPECT_EQ(r.exit_code, 0) << command[0] << ": " << r.err;
    EXPECT_EQ(r.out, "") << command[0];
    EXPECT_EQ(read_text(file).value_or("<missing>"), plain.out) << command[0];

    // An input error leaves what was there.
    { std::ofstream(file) << "before\n"; }
    std::vector<std::string> broken = to_file;
    broken.push_back("--no-such-option");
    EXPECT_EQ(mdesc(broken).exit_code, 2);
    EXPECT_EQ(read_text(file).value_or(""), "before\n") << command[0];
  }
  // A failed run: the file is not touched.
  const fs::path file = scratch("failed.out");
  { std::ofstream(file) << "kept\n"; }
  const ProcessResult r =
      mdesc({"score", kDomain, kWorld, "no-such.trace.ndjson", "-o", file.string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(read_text(file).value_or(""), "kept\n");
  // lint's text diagnostics go to standard error, so -o asks for a report format.
  const ProcessResult text = mdesc({"lint", kDomain, "-o", file.string()});
  EXPECT_EQ(text.exit_code, 2);
  EXPECT_NE(text.err.find("--format json"), std::string::npos) << text.err;
}

TEST(ScoreCsv, OneHeaderForAllTracesAndARowPerCommit) {
  const ProcessResult r = mdesc({"score", kDomain, kWorld, kTrace, kStudy, "--format", "csv"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::istringstream lines(r.out);
  std::string line;
  std::getline(lines, line);
  EXPECT_EQ(line,
            "trace,kind,t,intention,p,feasible,action1,cost1,p1,action2,cost2,p2,action3,cost3,p3");
  std::size_t headers = 0, commits = 0, rows = 0;
  std::set<std::string> traces;
  for (; std::getline(lines, line); ++rows) {
    headers += line.find("kind,t,intention") != std::string::npos;
    // Every row has the header's 15 fields (no field of these traces holds a comma).
    EXPECT_EQ(std::count(line.begin(), line.end(), ','), 14) << line;
    traces.insert(line.substr(0, line.find(',')));
    const std::string kind =
        line.substr(line.find(',') + 1, line.find(',', line.find(',') + 1) - line.find(',') - 1);
    EXPECT_TRUE(kind == "sample" || kind == "grasp" || kind == "release" || kind == "commit")
        << line;
    commits += kind != "sample";
  }
  EXPECT_EQ(headers, 0u);
  EXPECT_EQ(traces, (std::set<std::string>{kTrace, kStudy}));
  // pick-sponge commits pick and place; the study trace grasps and releases.
  EXPECT_GE(commits, 3u) << r.out;
  // A commit row names the action committed and the actions feasible after it.
  EXPECT_NE(r.out.find(kTrace + ",commit,14.69,pick sponge1 table1 jaco,,2,,,,"), std::string::npos)
      << r.out;

  // --top 0: as many ranked columns as the world has reachable actions.
  const ProcessResult reachable = mdesc({"ground", kDomain, kWorld, "--reachable", "--count"});
  ASSERT_EQ(reachable.exit_code, 0) << reachable.err;
  const int n = std::stoi(reachable.out);
  const ProcessResult all =
      mdesc({"score", kDomain, kWorld, kTrace, "--format", "csv", "--top", "0"});
  ASSERT_EQ(all.exit_code, 0) << all.err;
  const std::string header = all.out.substr(0, all.out.find('\n'));
  EXPECT_NE(header.find(fmt::format(",action{0},cost{0},p{0}", n)), std::string::npos) << header;
  EXPECT_EQ(header.find(fmt::format(",action{}", n + 1)), std::string::npos) << header;

  // --summary: segments and commits, one header.
  const ProcessResult summary =
      mdesc({"score", kDomain, kWorld, kTrace, kStudy, "--format", "csv", "--summary"});
  ASSERT_EQ(summary.exit_code, 0) << summary.err;
  EXPECT_EQ(summary.out.rfind("trace,kind,start,end,intention,p_max,samples,feasible\n", 0), 0u)
      << summary.out;
  EXPECT_EQ(summary.out.find("start,end", summary.out.find('\n')), std::string::npos)
      << summary.out;
  EXPECT_NE(summary.out.find(kTrace + ",segment,"), std::string::npos) << summary.out;
  EXPECT_NE(summary.out.find(kTrace + ",commit,14.69,14.69,pick sponge1 table1 jaco,,,2\n"),
            std::string::npos)
      << summary.out;
}

}  // namespace
}  // namespace mdesc::testing
