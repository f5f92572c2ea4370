#pragma once
// The command line as data (read back from the CLI11 definition that make_app builds), and
// the bash, zsh and fish completion scripts generated from it. completions/ holds the
// generated scripts; tests/docs checks them, and the man pages, against this model so that
// help, man pages and completions cannot drift apart.

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "common.hpp"

namespace mdesc::cli {

/// One option, flag or positional argument.
struct CliOption {
  std::vector<std::string> names;  ///< "-h", "--help", "-W"; empty for positionals
  std::string positional;          ///< "DOMAIN" for positionals, else empty
  std::string description;
  bool takes_value = false;             ///< false for flags
  bool repeatable = false;              ///< may be given several times / takes several values
  std::vector<std::string> choices;     ///< the values an IsMember check allows
  std::vector<std::string> extensions;  ///< file formats ("pddl", "json"); {"*"}: any file
  bool subcommand_names = false;        ///< completes a subcommand name (help SUBCOMMAND)
};

struct CliCommand {
  std::string name;
  std::string description;
  std::vector<CliOption> options;  ///< flags and options, then positionals in order
};

struct CliModel {
  std::vector<CliOption> root_options;
  std::vector<CliCommand> commands;  ///< visible subcommands, in definition order
};

/// Reads the model back from a CLI11 app. Hidden subcommands and options (empty group) are
/// left out. File kinds come from type names (common.hpp, kAnyFile), choices from
/// CLI::IsMember checks.
CliModel describe_cli(const CLI::App& app);

enum class Shell { kBash, kZsh, kFish };

/// The completion script for `shell`, deterministic for a given model.
std::string completion_script(const CliModel& model, Shell shell);

/// Hidden `mdesc __complete bash|zsh|fish`: prints the script (for packagers).
void setup_complete(CLI::App& app, RunState& state);

}  // namespace mdesc::cli
