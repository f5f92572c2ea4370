#pragma once
// The command line as data (shell::CliModel), read back from the CLI11 definition that
// make_app builds; the completion scripts are generated from it by the shell module.
// completions/ holds the generated scripts; tests/docs checks them, and the man pages,
// against this model.

#include <CLI/CLI.hpp>

#include "common.hpp"
#include "mdesc/shell/completion.hpp"

namespace mdesc::cli {

/// Reads the model back from a CLI11 app. Hidden subcommands and options (empty group) are
/// left out. File kinds come from type names (common.hpp, kAnyFile), choices from
/// CLI::IsMember checks.
shell::CliModel describe_cli(const CLI::App& app);

/// Hidden `mdesc __complete bash|zsh|fish`: prints the script (for packagers).
void setup_complete(CLI::App& app, RunState& state);

}  // namespace mdesc::cli
