#pragma once
// The -o/--output option of every subcommand that writes a result; the writing itself is
// shell::write_file_atomically (mdesc/shell/output_file.hpp), wrapped here too for the
// subcommands that write result files of their own.

#include <CLI/CLI.hpp>
#include <functional>
#include <string>

#include "common.hpp"
#include "mdesc/shell/output_file.hpp"

namespace mdesc::cli {

/// Writes `text` to `path` (shell::write_file_atomically); false after saying why (MD0901).
bool write_file(Io& io, const std::string& path, const std::string& text);

/// -o/--output FILE, the same in every subcommand that writes a result to standard output.
CLI::Option* add_output_option(CLI::App* sub, std::string& path, const std::string& what);

/// Runs a subcommand with its standard output going to `path` (empty or "-": standard output
/// itself). The result is collected, passed through the same control-character filter, and
/// written with write_file_atomically() once the run ends with a result (exit 0 or 1); after
/// a usage or input error (exit 2) the file is left as it was.
int run_with_output(const std::string& path, Io& io, const std::function<int(Io&)>& run);

}  // namespace mdesc::cli
