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

/// A trace without its header line: the header names the world relative to where the trace
/// was written, which differs between a temporary folder and the committed one.
inline std::string without_header(const std::optional<std::string>& text) {
  if (!text) return "<missing>";
  const auto nl = text->find('\n');
  return nl == std::string::npos ? std::string() : text->substr(nl + 1);
}

/// The world named by a committed trace's header exists beside the trace ("world" relative
/// to the trace's folder). Reads the header line only.
inline bool header_world_exists(const std::filesystem::path& trace) {
  const auto text = read_text(trace);
  if (!text) return false;
  const std::string header = text->substr(0, text->find('\n'));
  const std::string key = "\"world\":\"";
  const auto at = header.find(key);
  if (at == std::string::npos) return false;
  const auto end = header.find('"', at + key.size());
  if (end == std::string::npos) return false;
  return std::filesystem::exists(trace.parent_path() /
                                 header.substr(at + key.size(), end - at - key.size()));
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
