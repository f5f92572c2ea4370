#pragma once
// The end every setup_<cmd> shares: the help's footer, -o/--output for a command whose result
// goes to standard output, and the callback that runs the command and keeps its exit code.

#include <CLI/CLI.hpp>
#include <functional>
#include <string>

#include "common.hpp"

namespace mdesc::cli {

/// A run of the subcommand on the given streams; returns the exit code.
using RunFn = std::function<int(Io&)>;

/// Sets `footer`, adds -o/--output into `output` (described as `what`), and runs `run` with
/// its standard output going there (run_with_output). `output` must live as long as `run`
/// (both belong to the subcommand's options, which `run` holds).
void finish_subcommand(CLI::App* sub, RunState& state, const std::string& footer,
                       std::string& output, const std::string& what, RunFn run);

/// The same for a subcommand that writes its result itself (live, simulate): no -o.
void finish_subcommand(CLI::App* sub, RunState& state, const std::string& footer, RunFn run);

}  // namespace mdesc::cli
