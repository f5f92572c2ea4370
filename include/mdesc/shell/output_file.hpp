#pragma once
// Writing result files (-o, --plot, --fix, fit's PARAMS.json) so that a reader never sees half
// a file, and so that writing never replaces what is not an ordinary file (docs/hardening.md).

#include <chrono>
#include <string>

#include "mdesc/diag/expected.hpp"

namespace mdesc::shell {

/// How long a write waits for a FIFO's reader to appear or to read (then it fails).
inline constexpr std::chrono::milliseconds kPeerWait{10'000};

/// Writes `text` to `path`. A regular file (new, or with one link) is written to a temporary
/// beside it, synced and renamed over the target: a new file gets mode 0666 minus the umask,
/// an existing one keeps its mode, owner and group, and a symbolic link is followed (it stays
/// a link). A file with several hard links, or whose owner cannot be given to the temporary,
/// is rewritten in place (the links stay; not atomic). A character device (/dev/null) or a
/// FIFO is written through, waiting at most kPeerWait for a reader. MD0901 (FileUnavailable,
/// "cannot write 'PATH': ...") when the file cannot be written.
diag::Status write_file_atomically(const std::string& path, const std::string& text);

}  // namespace mdesc::shell
