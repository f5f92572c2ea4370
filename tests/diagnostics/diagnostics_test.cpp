// Runs parse + check over every tests/diagnostics/**/*.pddl and verifies the diagnostics
// against the file's own `; expect:` comments (support/verify.hpp for the syntax).
//
// Extra directives:
//   ; verify-domain: ../domains/small.pddl   a problem file is checked against this domain
//                                            (relative to the problem file); the domain's
//                                            own expectations are verified too
//   ; verify-options: werror no-GROUP error=CODE error-limit=N
//                                            diagnostic options, as lint's -W/--werror/...

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "mdesc/diag/diagnostic.hpp"
#include "mdesc/sema/check.hpp"
#include "mdesc/syntax/parser.hpp"
#include "support/files.hpp"
#include "support/paths.hpp"
#include "support/process.hpp"
#include "support/verify.hpp"

namespace mdesc::testing {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> expectation_files() {
  std::vector<fs::path> files;
  std::error_code ec;
  fs::path root = source_dir() / "tests" / "diagnostics";
  for (const auto& e : fs::recursive_directory_iterator(root, ec))
    if (e.is_regular_file() && e.path().extension() == ".pddl")
      files.push_back(fs::relative(e.path(), source_dir()));
  std::sort(files.begin(), files.end());
  return files;
}

/// The text after `; NAME:` on some line of `text`, or nullopt.
std::optional<std::string> directive(std::string_view text, std::string_view name) {
  std::string key = std::string(name) + ":";
  std::size_t at = text.find(key);
  if (at == std::string_view::npos) return std::nullopt;
  std::size_t end = text.find('\n', at);
  std::string value(
      text.substr(at + key.size(), end == std::string_view::npos ? end : end - at - key.size()));
  while (!value.empty() && std::isspace(static_cast<unsigned char>(value.back()))) value.pop_back();
  std::size_t first = 0;
  while (first < value.size() && std::isspace(static_cast<unsigned char>(value[first]))) ++first;
  return value.substr(first);
}

diag::DiagOptions options_from(std::string_view text) {
  diag::DiagOptions o;
  auto line = directive(text, "verify-options");
  if (!line) return o;
  for (const std::string& word : split_words(*line)) {
    if (word == "werror") {
      o.warnings_as_errors = true;
    } else if (word.rfind("no-", 0) == 0) {
      o.disabled.push_back(word.substr(3));
    } else if (word.rfind("error=", 0) == 0) {
      o.errors.push_back(word.substr(6));
    } else if (word.rfind("error-limit=", 0) == 0) {
      o.error_limit = std::stoul(word.substr(12));
    } else {
      ADD_FAILURE() << "unknown verify-options word '" << word << "'";
    }
  }
  return o;
}

class InlineExpectations : public ::testing::TestWithParam<fs::path> {};

TEST_P(InlineExpectations, DiagnosticsMatchComments) {
  const fs::path path = GetParam();
  source::SourceManager sm;
  auto read = sm.read_file(path.string());
  ASSERT_TRUE(read.ok()) << path << ": " << read.message;
  std::string_view text = sm.text(read.file);
  diag::DiagnosticEngine engine(options_from(text));
  std::vector<source::FileId> files{read.file};

  syntax::ParsedFile parsed = syntax::parse_file(sm, read.file, engine);
  if (parsed.problem) {
    auto domain_path = directive(text, "verify-domain");
    ASSERT_TRUE(domain_path) << path
                             << " is a problem: name its domain with '; verify-domain: FILE'";
    auto dread = sm.read_file((path.parent_path() / *domain_path).string());
    ASSERT_TRUE(dread.ok()) << *domain_path << ": " << dread.message;
    files.push_back(dread.file);
    syntax::ParsedFile domain = syntax::parse_file(sm, dread.file, engine);
    ASSERT_TRUE(domain.domain) << *domain_path << " holds no domain";
    sema::check_domain(sm, *domain.domain, engine);
    sema::check_problem(sm, *domain.domain, *parsed.problem, engine);
  } else if (parsed.domain) {
    sema::check_domain(sm, *parsed.domain, engine);
  }
  engine.sort_by_location();
  std::string report = verify_diagnostics(sm, files, engine.diagnostics());
  EXPECT_TRUE(report.empty()) << path.string() << ":\n" << report;
}

std::string test_name(const ::testing::TestParamInfo<fs::path>& info) {
  std::string name =
      info.param.lexically_relative("tests/diagnostics").replace_extension().string();
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return name;
}

INSTANTIATE_TEST_SUITE_P(Files, InlineExpectations, ::testing::ValuesIn(expectation_files()),
                         test_name);

// A folder that yields no file must fail, not pass with zero tests.
TEST(InlineExpectationFiles, TheFolderHoldsFiles) {
  EXPECT_GE(expectation_files().size(), 10u) << "no .pddl files with expectations found under "
                                             << (source_dir() / "tests" / "diagnostics");
}

}  // namespace
}  // namespace mdesc::testing
