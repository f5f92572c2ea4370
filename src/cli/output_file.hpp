#pragma once
// Writing result files (eval --plot, simulate -o) so that a reader never sees half a file.

#include <string>

namespace mdesc::cli {

/// Writes `text` to `path` through a temporary file beside it (same file system), synced and
/// renamed over the target; a new file gets mode 0666 minus the umask, an existing one keeps
/// its mode, and a symbolic link is followed (it stays a link). Returns an error message,
/// empty on success.
std::string write_file_atomically(const std::string& path, const std::string& text);

}  // namespace mdesc::cli
