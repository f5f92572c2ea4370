#pragma once
// Small file helpers for tests that compare against checked-in expectations.

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace mdesc::testing {

/// The whole file, or nullopt when it does not exist or cannot be read.
inline std::optional<std::string> read_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Every `.pddl` file under `dir`, recursively, in a stable order.
inline std::vector<std::filesystem::path> pddl_files(const std::filesystem::path& dir) {
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir))
    if (e.is_regular_file() && e.path().extension() == ".pddl") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  return files;
}

inline bool write_text(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  return static_cast<bool>(out);
}

/// MDESC_UPDATE_GOLDEN=1: tests rewrite their expectations (golden files, generated
/// completions, generated man page sections) instead of comparing. Review with git diff.
inline bool update_golden() {
  const char* v = std::getenv("MDESC_UPDATE_GOLDEN");
  return v && std::string(v) == "1";
}

}  // namespace mdesc::testing
