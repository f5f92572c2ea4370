#pragma once
// Where tests find the repository, the built binary and the optional shared corpus.

#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>

namespace mdesc::testing {

inline std::filesystem::path source_dir() { return MDESC_SOURCE_DIR; }
inline std::filesystem::path mdesc_binary() { return MDESC_BINARY; }

/// $MDESC_SHARED_DIR/corpus/ipc when present (CI sets it); tests GTEST_SKIP otherwise.
inline std::optional<std::filesystem::path> ipc_corpus() {
  const char* shared = std::getenv("MDESC_SHARED_DIR");
  if (!shared || !*shared) return std::nullopt;
  std::filesystem::path p = std::filesystem::path(shared) / "corpus" / "ipc";
  if (!std::filesystem::is_directory(p)) return std::nullopt;
  return p;
}

}  // namespace mdesc::testing
