#pragma once
// A scratch folder for a test's files: fresh under the system temp dir, removed with all it
// holds when the test ends, so that tests running at once never share one.

#include <stdlib.h>

#include <filesystem>
#include <string>
#include <system_error>

namespace mdesc::testing {

struct ScratchFolder {
  std::filesystem::path path;
  /// `prefix` names the folder ("mdesc-shell-out" -> /tmp/mdesc-shell-out-Ab12Cd).
  explicit ScratchFolder(const std::string& prefix) {
    std::string pattern = (std::filesystem::temp_directory_path() / (prefix + "-XXXXXX")).string();
    if (::mkdtemp(pattern.data())) path = pattern;
  }
  ~ScratchFolder() {
    std::error_code ec;
    if (!path.empty()) std::filesystem::remove_all(path, ec);
  }
  ScratchFolder(const ScratchFolder&) = delete;
  ScratchFolder& operator=(const ScratchFolder&) = delete;
};

}  // namespace mdesc::testing
