// Every code of the diagnostics table (include/mdesc/diag/diagnostics.def) is emitted by some
// test input whose output a suite checks (issue 14). The codes come from
// diag::all_diagnostics(), so a code added to the table fails here until an input emits it.
// The evidence is taken only from what a suite verifies:
//   - an `; expect: KIND[MDnnnn]` directive in a tests/diagnostics/**/*.pddl file, which
//     InlineExpectations checks against what mdesc reports (support/verify.hpp); an
//     expectation without a code does not count, as nothing checks its code;
//   - a code in the expected stdout or stderr of a golden CLI case (a tests/cli/<case>/ folder
//     with a `cmd`), which GoldenCli compares with what the binary prints: "[MDnnnn]" after a
//     text diagnostic or a fix-it, "code": "MDnnnn" in lint's JSON, "ruleId": "MDnnnn" in
//     SARIF.
// The bad-input suite (tests/badinput) checks exit codes and messages, not codes, so it is no
// evidence here.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <regex>
#include <string>
#include <vector>

#include "mdesc/diag/diagnostic.hpp"
#include "mdesc/source/source.hpp"
#include "support/files.hpp"
#include "support/paths.hpp"
#include "support/verify.hpp"

namespace mdesc::testing {
namespace {

namespace fs = std::filesystem;

/// Code ("MD0301") -> the test inputs that show it emitted.
using Evidence = std::map<std::string, std::vector<std::string>>;

/// The files InlineExpectations runs (diagnostics_test.cpp): every tests/diagnostics/**/*.pddl.
std::vector<fs::path> inline_expectation_files() {
  std::vector<fs::path> files;
  std::error_code ec;
  for (const auto& e : fs::recursive_directory_iterator(source_dir() / "tests" / "diagnostics", ec))
    if (e.is_regular_file() && e.path().extension() == ".pddl") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  return files;
}

/// The folders GoldenCli runs (cli/golden_test.cpp): every tests/cli/<case>/ with a `cmd`.
std::vector<fs::path> golden_cases() {
  std::vector<fs::path> cases;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(source_dir() / "tests" / "cli", ec))
    if (e.is_directory() && fs::exists(e.path() / "cmd")) cases.push_back(e.path());
  std::sort(cases.begin(), cases.end());
  return cases;
}

/// Adds the codes of the `; expect: KIND[MDnnnn]` directives of `path`; returns how many.
std::size_t add_inline_evidence(const fs::path& path, Evidence& evidence) {
  source::SourceManager sm;
  auto read = sm.read_file(path.string());
  if (!read.ok()) {
    ADD_FAILURE() << path << ": " << read.message;
    return 0;
  }
  std::size_t n = 0;
  const std::string where = fs::relative(path, source_dir()).generic_string();
  for (const Expectation& e : parse_expectations(sm, read.file).items) {
    if (!e.code) continue;
    evidence[diag::code_string(*e.code)].push_back(where);
    ++n;
  }
  return n;
}

/// Adds the codes in the expected stdout and stderr of the golden case `dir`; returns how many.
std::size_t add_golden_evidence(const fs::path& dir, Evidence& evidence) {
  static const std::regex code(R"re(\[(MD[0-9]{4})\]|"(?:code|ruleId)": ?"(MD[0-9]{4})")re");
  std::size_t n = 0;
  for (const char* stream : {"stdout", "stderr"}) {
    const std::string text = read_text(dir / stream).value_or("");
    const std::string where = fs::relative(dir / stream, source_dir()).generic_string();
    for (std::sregex_iterator it(text.begin(), text.end(), code), end; it != end; ++it) {
      evidence[(*it)[1].matched ? (*it)[1].str() : (*it)[2].str()].push_back(where);
      ++n;
    }
  }
  return n;
}

TEST(DiagnosticCoverage, EveryCodeIsEmittedBySomeTestInput) {
  Evidence evidence;
  const std::vector<fs::path> files = inline_expectation_files();
  const std::vector<fs::path> cases = golden_cases();
  // An empty or moved folder must fail, not leave every code without evidence unnoticed.
  ASSERT_FALSE(files.empty()) << "no .pddl files under "
                              << (source_dir() / "tests" / "diagnostics");
  ASSERT_FALSE(cases.empty()) << "no golden CLI cases under " << (source_dir() / "tests" / "cli");
  std::size_t inline_codes = 0;
  std::size_t golden_codes = 0;
  for (const fs::path& f : files) inline_codes += add_inline_evidence(f, evidence);
  for (const fs::path& c : cases) golden_codes += add_golden_evidence(c, evidence);
  ASSERT_GT(inline_codes, 0u) << "no `; expect: KIND[MDnnnn]` directive found in " << files.size()
                              << " inline-expectation files";
  ASSERT_GT(golden_codes, 0u) << "no diagnostic code found in the expected output of "
                              << cases.size() << " golden CLI cases";

  ASSERT_FALSE(diag::all_diagnostics().empty()) << "the diagnostics table is empty";
  for (const diag::DiagInfo& d : diag::all_diagnostics()) {
    const std::string c = diag::code_string(d.id);
    const auto it = evidence.find(c);
    if (it == evidence.end()) {
      ADD_FAILURE()
          << c << " (" << d.name << ", " << d.group << ": " << d.summary
          << ") is emitted by no test input: add an inline-expectation file under "
             "tests/diagnostics/ with `; expect: "
          << diag::severity_name(d.default_severity) << "[" << c
          << "]...`, or a golden CLI case under tests/cli/ whose expected output shows it";
    }
  }
}

}  // namespace
}  // namespace mdesc::testing
