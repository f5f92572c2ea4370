#pragma once
// The command line as plain data, and the bash, zsh and fish completion scripts generated
// from it. The data knows nothing of the option parser: src/cli reads it back from its CLI11
// definition (describe_cli), so that help, man pages and completions cannot drift apart.

#include <string>
#include <string_view>
#include <vector>

namespace mdesc::shell {

/// One option, flag or positional argument.
struct CliOption {
  std::vector<std::string> names;  ///< "-h", "--help", "-W"; empty for positionals
  std::string positional;          ///< "DOMAIN" for positionals, else empty
  std::string description;
  bool takes_value = false;             ///< false for flags
  bool repeatable = false;              ///< may be given several times / takes several values
  std::vector<std::string> choices;     ///< the values the option allows, when it names them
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

/// The type name of an argument that may be any file; see read_type_name().
inline constexpr std::string_view kAnyFileType = "FILE";

/// Fills `option`'s choices, extensions and subcommand_names from the type name the help shows
/// for it: a base type, then one ':'-separated part per check, a "{a,b,c}" part naming the
/// values allowed ("TEXT:{text,json,sarif}"). A base of upper-case file formats joined by '|'
/// ("JSON|PDDL") completes files with those extensions, kAnyFileType any file, "SUBCOMMAND" a
/// subcommand name.
void read_type_name(std::string_view type_name, CliOption& option);

enum class Shell { kBash, kZsh, kFish };

/// The completion script for `shell`, deterministic for a given model.
std::string completion_script(const CliModel& model, Shell shell);

}  // namespace mdesc::shell
