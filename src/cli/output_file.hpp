#pragma once
// Writing result files (-o, --plot, --fix, fit's PARAMS.json) so that a reader never sees half
// a file, and so that writing never replaces what is not an ordinary file (docs/hardening.md).

#include <CLI/CLI.hpp>
#include <chrono>
#include <functional>
#include <string>

#include "common.hpp"

namespace mdesc::cli {

/// How long a write waits for a FIFO's reader to appear or to read (then it fails).
inline constexpr std::chrono::milliseconds kPeerWait{10'000};

/// Writes `text` to `path`. A regular file (new, or with one link) is written to a temporary
/// beside it, synced and renamed over the target: a new file gets mode 0666 minus the umask,
/// an existing one keeps its mode, owner and group, and a symbolic link is followed (it stays
/// a link). A file with several hard links, or whose owner cannot be given to the temporary,
/// is rewritten in place (the links stay; not atomic). A character device (/dev/null) or a
/// FIFO is written through, waiting at most kPeerWait for a reader. Returns an error message,
/// empty on success.
std::string write_file_atomically(const std::string& path, const std::string& text);

/// -o/--output FILE, the same in every subcommand that writes a result to standard output.
CLI::Option* add_output_option(CLI::App* sub, std::string& path, const std::string& what);

/// Runs a subcommand with its standard output going to `path` (empty or "-": standard output
/// itself). The result is collected, passed through the same control-character filter, and
/// written with write_file_atomically() once the run ends with a result (exit 0 or 1); after
/// a usage or input error (exit 2) the file is left as it was.
int run_with_output(const std::string& path, Io& io, const std::function<int(Io&)>& run);

}  // namespace mdesc::cli
