#include "mdesc/shell/usage.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "mdesc/diag/suggest.hpp"

namespace mdesc::shell {

std::string usage_error_message(const CommandWords& words, const std::vector<std::string>& args,
                                const std::string& what) {
  // First word that is not an option: the subcommand the user meant.
  const std::string* sub = nullptr;
  std::string first;
  for (const std::string& a : args) {
    if (a.empty() || a[0] == '-') continue;
    first = a;
    auto known = std::find(words.subcommands.begin(), words.subcommands.end(), a);
    if (known != words.subcommands.end()) sub = &*known;
    break;
  }
  if (!first.empty() && !sub) {
    auto near = diag::closest_match(first, words.visible);
    return fmt::format(
        "mdesc: error: unknown subcommand '{}'{}\nRun 'mdesc --help' for the list of "
        "subcommands.\n",
        first, near ? fmt::format("; did you mean '{}'?", *near) : std::string());
  }
  std::string msg = what;
  // An unknown option: suggest the closest one of that subcommand.
  static const std::vector<std::string> kNone;
  const std::vector<std::string>* opts = &words.root_options;
  if (sub) {
    auto it = words.options.find(*sub);
    opts = it == words.options.end() ? &kNone : &it->second;
  }
  for (const std::string& a : args) {
    if (a.rfind("--", 0) != 0) continue;
    std::string name = a.substr(0, a.find('='));
    if (std::find(opts->begin(), opts->end(), name) != opts->end()) continue;
    if (auto near = diag::closest_match(name, *opts)) {
      msg = fmt::format("unknown option '{}'; did you mean '{}'?", name, *near);
      break;
    }
  }
  const std::string help = sub ? fmt::format("mdesc {} --help", *sub) : "mdesc --help";
  return fmt::format("mdesc: error: {}\nRun '{}' for usage and an example.\n", msg, help);
}

}  // namespace mdesc::shell
