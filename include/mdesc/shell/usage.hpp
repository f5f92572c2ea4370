#pragma once
// The message for a command line the option parser rejected: "mdesc: error: ..." with a
// did-you-mean for an unknown subcommand or option, and where to find help. The command line
// is given as plain data (the CLI reads it from its parser), so the wording is tested alone.

#include <map>
#include <string>
#include <vector>

namespace mdesc::shell {

/// The words a command line may use.
struct CommandWords {
  std::vector<std::string> subcommands;   ///< every subcommand, hidden ones too
  std::vector<std::string> visible;       ///< the subcommands --help lists (the suggestions)
  std::vector<std::string> root_options;  ///< long options: "--version"
  std::map<std::string, std::vector<std::string>> options;  ///< long options per subcommand
};

/// `args` are the arguments after the program name; `what` is the parser's own message,
/// used when no better one is found.
std::string usage_error_message(const CommandWords& words, const std::vector<std::string>& args,
                                const std::string& what);

}  // namespace mdesc::shell
