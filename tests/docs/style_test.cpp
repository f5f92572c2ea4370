// The house style runs: every C++ file of the project is as `clang-format` (Debian's, with the
// repository's .clang-format) would write it. scripts/deps.sh installs clang-format at the test
// level, so the suite fails rather than skips when it is missing.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "support/paths.hpp"
#include "support/process.hpp"

namespace mdesc::testing {
namespace {

namespace fs = std::filesystem;

/// The project's C++ sources and headers, sorted (build folders are not under these roots).
std::vector<std::string> cpp_files() {
  std::vector<std::string> files;
  for (const char* root : {"src", "include", "tests", "fuzz", "bench"}) {
    const fs::path dir = source_dir() / root;
    if (!fs::is_directory(dir)) continue;
    for (const auto& entry : fs::recursive_directory_iterator(dir)) {
      const std::string ext = entry.path().extension().string();
      if (entry.is_regular_file() && (ext == ".cpp" || ext == ".hpp" || ext == ".h"))
        files.push_back(fs::relative(entry.path(), source_dir()).string());
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::string find_clang_format() {
  for (const char* name : {"/usr/bin/clang-format", "/usr/bin/clang-format-14"})
    if (fs::exists(name)) return name;
  return {};
}

TEST(Style, EveryCppFileIsClangFormatted) {
  const std::vector<std::string> files = cpp_files();
  ASSERT_GT(files.size(), 100u) << "found too few C++ files under " << source_dir();
  const std::string clang_format = find_clang_format();
  ASSERT_FALSE(clang_format.empty()) << "clang-format is missing: scripts/deps.sh test installs it";
  ProcessOptions options;
  options.cwd = source_dir();
  options.timeout = std::chrono::milliseconds(120000);
  // In batches, so that one command line stays short.
  for (std::size_t at = 0; at < files.size(); at += 64) {
    std::vector<std::string> argv{clang_format, "--dry-run", "-Werror", "--style=file"};
    argv.insert(argv.end(), files.begin() + static_cast<std::ptrdiff_t>(at),
                files.begin() + static_cast<std::ptrdiff_t>(std::min(at + 64, files.size())));
    const ProcessResult r = run_process(argv, options);
    EXPECT_EQ(r.exit_code, 0) << "not clang-formatted (run clang-format -i on them):\n"
                              << r.err.substr(0, 4000);
  }
}

}  // namespace
}  // namespace mdesc::testing
