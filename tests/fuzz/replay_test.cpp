// Fuzz regressions: every input a harness once failed on (tests/fuzz/regressions/HARNESS/),
// the minimized corpus of the campaigns (fuzz/corpus/HARNESS/) and the hand-written seeds
// (fuzz/seeds/) go through the same harness code as under libFuzzer
// (fuzz/fuzz_*.cpp, built here with MDESC_FUZZ_REPLAY so that a broken property throws).
// In the sanitizer build the replay runs under ASan and UBSan too. A new finding: save the
// minimised input in the harness's folder with a name that says what it broke.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <functional>
#include <map>
#include <vector>

#include "fuzz_support.hpp"
#include "support/files.hpp"
#include "support/paths.hpp"

namespace mdesc::testing {
namespace {

namespace fs = std::filesystem;
using Harness = std::function<void(std::string_view)>;

const std::map<std::string, Harness>& harnesses() {
  static const std::map<std::string, Harness> h = {
      {"fuzz_pddl", fuzz::one_pddl_input},
      {"fuzz_world", fuzz::one_world_input},
      {"fuzz_trace_ndjson",
       [](std::string_view in) { fuzz::one_trace_input(in, trace::TraceFormat::kNdjson); }},
      {"fuzz_trace_csv",
       [](std::string_view in) { fuzz::one_trace_input(in, trace::TraceFormat::kCsv); }},
  };
  return h;
}

std::vector<fs::path> files_in(const fs::path& dir) {
  std::vector<fs::path> files;
  if (fs::is_directory(dir))
    for (const auto& e : fs::directory_iterator(dir))
      if (e.is_regular_file()) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  return files;
}

void replay(const std::string& harness, const fs::path& file) {
  SCOPED_TRACE(file.string());
  std::optional<std::string> text = read_text(file);
  ASSERT_TRUE(text) << "cannot read " << file;
  EXPECT_NO_THROW(harnesses().at(harness)(*text));
}

TEST(FuzzReplay, EveryRegressionFolderIsAHarness) {
  for (const auto& e : fs::directory_iterator(source_dir() / "tests/fuzz/regressions"))
    EXPECT_TRUE(harnesses().count(e.path().filename().string()))
        << e.path() << " is not named after a harness of fuzz/";
}

TEST(FuzzReplay, Regressions) {
  std::size_t count = 0;
  for (const auto& [name, run] : harnesses())
    for (const fs::path& f : files_in(source_dir() / "tests/fuzz/regressions" / name)) {
      replay(name, f);
      ++count;
    }
  EXPECT_GT(count, 0u);
}

TEST(FuzzReplay, CheckedInCorpus) {
  // The minimized corpus of the campaigns (fuzz/corpus/HARNESS/, docs/hardening.md), each
  // file through its harness: what the fuzzers reached stays reached without libFuzzer.
  const fs::path corpus = source_dir() / "fuzz/corpus";
  for (const auto& [name, run] : harnesses()) {
    const std::vector<fs::path> files = files_in(corpus / name);
    EXPECT_FALSE(files.empty()) << "no corpus for " << name;
    for (const fs::path& f : files) {
      // Small files only: the corpus is replayed by every test run, in both builds.
      EXPECT_LE(fs::file_size(f), 16384u) << f;
      replay(name, f);
    }
  }
  for (const auto& e : fs::directory_iterator(corpus))
    EXPECT_TRUE(harnesses().count(e.path().filename().string()))
        << e.path() << " is not named after a harness of fuzz/";
}

TEST(FuzzReplay, SeedsAndExamples) {
  // The seeds run.sh starts from, each through the harness of its kind.
  std::size_t count = 0;
  for (const fs::path& f : files_in(source_dir() / "fuzz/seeds")) {
    const std::string name = f.filename().string();
    const bool csv = name.ends_with(".csv");
    replay(csv ? "fuzz_trace_csv" : "fuzz_trace_ndjson", f);
    ++count;
  }
  for (const fs::path& f : files_in(source_dir() / "domains")) {
    replay("fuzz_pddl", f);
    ++count;
  }
  EXPECT_GE(count, 4u);
}

TEST(FuzzReplay, HarnessPropertiesCanFail) {
  // The replay must be able to fail: a property violation throws instead of aborting.
  EXPECT_THROW(fuzz::require(false, "test"), std::runtime_error);
  EXPECT_NO_THROW(fuzz::require(true, "test"));
}

}  // namespace
}  // namespace mdesc::testing
