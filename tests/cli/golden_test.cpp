// Golden CLI tests (ninja's output_test, ripgrep's integration tests): each directory
// tests/cli/<case>/ holds
//   cmd       the arguments after `mdesc`: one per line, or one line split like a shell
//             (quotes and backslashes); a leading `mdesc` word is optional
//   stdin     optional: fed on standard input (else stdin is empty)
//   stdout    expected standard output  (missing: must be empty)
//   stderr    expected standard error   (missing: must be empty)
//   exit      expected exit code        (missing: 0)
//   workdir/  optional: copied to a fresh temporary directory that becomes the working
//             directory (for commands that write files, e.g. lint --fix); else the
//             working directory is the repository root
//   workdir.expected/  optional: what workdir/ must look like after the run
//   env       optional: NAME=VALUE lines set for the run (e.g. where a device is looked for)
//   requires  optional: what the build must have for the case to run, one word a line
//             ("ros": the ROS 1 backend); the case is skipped otherwise
// The binary runs with NO_COLOR=1 TERM=dumb. MDESC_UPDATE_GOLDEN=1 rewrites the
// expectations from what the binary does now (review them with git diff).

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <random>
#include <sstream>

#include "mdesc/live/input.hpp"
#include "support/diff.hpp"
#include "support/files.hpp"
#include "support/paths.hpp"
#include "support/process.hpp"

namespace mdesc::testing {
namespace {

namespace fs = std::filesystem;

struct GoldenCase {
  std::string name;
  fs::path dir;
};

// gtest prints parameters on failure; the name says which case it is.
void PrintTo(const GoldenCase& c, std::ostream* os) { *os << c.name; }

std::vector<GoldenCase> golden_cases() {
  std::vector<GoldenCase> cases;
  fs::path root = source_dir() / "tests" / "cli";
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(root, ec))
    if (entry.is_directory() && fs::exists(entry.path() / "cmd"))
      cases.push_back({entry.path().filename().string(), entry.path()});
  std::sort(cases.begin(), cases.end(),
            [](const GoldenCase& a, const GoldenCase& b) { return a.name < b.name; });
  return cases;
}

std::vector<std::string> parse_cmd(const std::string& text) {
  std::vector<std::string> lines;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t nl = text.find('\n', start);
    if (nl == std::string::npos) nl = text.size();
    lines.push_back(text.substr(start, nl - start));
    start = nl + 1;
  }
  while (!lines.empty() && lines.back().empty()) lines.pop_back();
  std::vector<std::string> args = lines.size() == 1 ? split_words(lines[0]) : lines;
  if (!args.empty() && args.front() == "mdesc") args.erase(args.begin());
  return args;
}

/// Every regular file under `dir`, by relative path.
std::map<std::string, std::string> snapshot(const fs::path& dir) {
  std::map<std::string, std::string> files;
  std::error_code ec;
  for (const auto& e : fs::recursive_directory_iterator(dir, ec))
    if (e.is_regular_file())
      files[fs::relative(e.path(), dir).generic_string()] = read_text(e.path()).value_or("");
  return files;
}

/// A fresh directory under the system temporary directory, removed at scope exit.
class ScratchDir {
 public:
  ScratchDir() {
    std::random_device rd;
    path_ =
        fs::temp_directory_path() / ("mdesc-golden-" + std::to_string(rd()) + std::to_string(rd()));
    fs::create_directories(path_);
  }
  ~ScratchDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

/// Writes `text` to `path`, or removes `path` when `text` is the default (empty / "0").
void update_file(const fs::path& path, const std::string& text, bool is_default) {
  std::error_code ec;
  if (is_default) {
    fs::remove(path, ec);
  } else {
    write_text(path, text);
  }
}

class GoldenCli : public ::testing::TestWithParam<GoldenCase> {};

/// The case's `requires` words the build lacks; empty when it can run.
std::string missing_requirement(const GoldenCase& c) {
  std::istringstream words(read_text(c.dir / "requires").value_or(""));
  for (std::string w; words >> w;) {
    if (w == "ros" && !live::built_with_ros()) return "a build with ROS 1";
    if (w != "ros") return "'" + w + "', which the golden runner does not know";
  }
  return {};
}

TEST_P(GoldenCli, OutputMatches) {
  const GoldenCase& c = GetParam();
  if (const std::string missing = missing_requirement(c); !missing.empty()) {
    if (missing.find("does not know") != std::string::npos)
      FAIL() << c.name << " requires " << missing;
    GTEST_SKIP() << c.name << " needs " << missing;
  }
  std::vector<std::string> argv{mdesc_binary().string()};
  for (auto& a : parse_cmd(read_text(c.dir / "cmd").value_or(""))) argv.push_back(a);

  ProcessOptions options;
  options.cwd = source_dir();
  options.stdin_text = read_text(c.dir / "stdin").value_or("");
  options.env = {{"NO_COLOR", "1"}, {"TERM", "dumb"}};
  std::istringstream env_lines(read_text(c.dir / "env").value_or(""));
  for (std::string line; std::getline(env_lines, line);)
    if (const auto eq = line.find('='); eq != std::string::npos && eq > 0)
      options.env[line.substr(0, eq)] = line.substr(eq + 1);
  std::optional<ScratchDir> scratch;
  if (fs::is_directory(c.dir / "workdir")) {
    scratch.emplace();
    fs::copy(c.dir / "workdir", scratch->path(), fs::copy_options::recursive);
    options.cwd = scratch->path();
  }
  ProcessResult r = run_process(argv, options);
  ASSERT_FALSE(r.timed_out) << "mdesc did not finish within the timeout";
  ASSERT_EQ(r.signal, 0) << "mdesc was killed by signal " << r.signal << "\nstderr:\n" << r.err;

  if (update_golden()) {
    update_file(c.dir / "stdout", r.out, r.out.empty());
    update_file(c.dir / "stderr", r.err, r.err.empty());
    update_file(c.dir / "exit", std::to_string(r.exit_code) + "\n", r.exit_code == 0);
    if (scratch) {
      auto after = snapshot(scratch->path());
      std::error_code ec;
      fs::remove_all(c.dir / "workdir.expected", ec);
      if (after != snapshot(c.dir / "workdir"))
        fs::copy(scratch->path(), c.dir / "workdir.expected", fs::copy_options::recursive);
    }
    std::cout << "updated " << c.dir << "\n";
    return;
  }

  std::string expected_exit = read_text(c.dir / "exit").value_or("0");
  while (!expected_exit.empty() && std::isspace(static_cast<unsigned char>(expected_exit.back())))
    expected_exit.pop_back();
  EXPECT_EQ(std::to_string(r.exit_code), expected_exit) << "exit code of mdesc; stderr:\n" << r.err;
  std::string out_diff = line_diff(read_text(c.dir / "stdout").value_or(""), r.out);
  EXPECT_TRUE(out_diff.empty()) << "stdout differs:\n" << out_diff;
  std::string err_diff = line_diff(read_text(c.dir / "stderr").value_or(""), r.err);
  EXPECT_TRUE(err_diff.empty()) << "stderr differs:\n" << err_diff;
  if (scratch && fs::is_directory(c.dir / "workdir.expected")) {
    auto want = snapshot(c.dir / "workdir.expected");
    auto got = snapshot(scratch->path());
    for (const auto& [name, text] : want) {
      auto it = got.find(name);
      if (it == got.end()) {
        ADD_FAILURE() << "workdir/" << name << " is missing after the run";
        continue;
      }
      std::string d = line_diff(text, it->second);
      EXPECT_TRUE(d.empty()) << "workdir/" << name << " differs:\n" << d;
    }
    for (const auto& [name, text] : got)
      EXPECT_TRUE(want.count(name)) << "workdir/" << name << " appeared but is not expected";
  } else if (scratch) {
    EXPECT_TRUE(snapshot(scratch->path()) == snapshot(c.dir / "workdir"))
        << "the run changed files in workdir/ but there is no workdir.expected/";
  }
}

std::string case_name(const ::testing::TestParamInfo<GoldenCase>& info) {
  std::string name = info.param.name;
  for (char& ch : name)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return name;
}

INSTANTIATE_TEST_SUITE_P(Cases, GoldenCli, ::testing::ValuesIn(golden_cases()), case_name);

// A folder that yields no case (moved, renamed, a cmd file renamed) must fail, not pass with
// zero tests: gtest reports an uninstantiated suite too, and this names the folder.
TEST(GoldenCliCases, TheFolderHoldsCases) {
  EXPECT_GE(golden_cases().size(), 10u)
      << "no golden cases (DIR/cmd) found under " << (source_dir() / "tests" / "cli");
}

}  // namespace
}  // namespace mdesc::testing
