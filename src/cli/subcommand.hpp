#pragma once
// The end every setup_<cmd> shares: the help's footer, -o/--output for a command whose result
// goes to standard output, and the callback that runs the command and keeps its exit code.

#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <string_view>

#include "common.hpp"
#include "session.hpp"

namespace mdesc::cli {

/// Says "mdesc: error: MESSAGE" on standard error; returns kExitInput, for `return`.
int input_error(Io& io, const std::string& message);

/// A subcommand that loads a task: `name`, its one-line `description`, and its DOMAIN and
/// WORLD arguments (add_task_arguments).
CLI::App* add_task_subcommand(CLI::App& app, const std::string& name,
                              const std::string& description, SessionPaths& paths, WorldFrom world,
                              bool required = true);

/// -j/--jobs N, for the subcommands that run traces at once (1 to 256).
CLI::Option* add_jobs_option(CLI::App* sub, unsigned& jobs, const std::string& help);

/// A run of the subcommand on the given streams; returns the exit code.
using RunFn = std::function<int(Io&)>;

/// The help footer of subcommand `name` (help_footers.cpp): an example and the exit status.
std::string help_footer(std::string_view name);

/// Sets the help footer, adds -o/--output into `output` (described as `what`), and runs `run` with
/// its standard output going there (run_with_output). `output` must live as long as `run`
/// (both belong to the subcommand's options, which `run` holds).
void finish_subcommand(CLI::App* sub, RunState& state, std::string& output, const std::string& what,
                       RunFn run);

/// The same for a subcommand that writes its result itself (live, simulate, fit, fmt, init,
/// lsp): no -o.
void finish_subcommand(CLI::App* sub, RunState& state, RunFn run);

}  // namespace mdesc::cli
