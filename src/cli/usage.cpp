#include "usage.hpp"

#include <fmt/format.h>

#include "mdesc/diag/suggest.hpp"

namespace mdesc::cli {
namespace {

std::vector<std::string> visible_subcommands(const CLI::App& app) {
  std::vector<std::string> names;
  for (const auto* s :
       app.get_subcommands([](const CLI::App* a) { return !a->get_group().empty(); }))
    names.push_back(s->get_name());
  return names;
}

std::vector<std::string> long_options(const CLI::App& app) {
  std::vector<std::string> names;
  for (const auto* o : app.get_options())
    for (const auto& l : o->get_lnames()) names.push_back("--" + l);
  return names;
}

}  // namespace

std::string usage_error_message(const CLI::App& app, int argc, const char* const* argv,
                                const std::string& what) {
  // First word that is not an option: the subcommand the user meant.
  const CLI::App* sub = nullptr;
  std::string first;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a.empty() || a[0] == '-') continue;
    first = a;
    for (const auto* s : app.get_subcommands({}))
      if (s->get_name() == a) sub = s;
    break;
  }
  if (!first.empty() && !sub) {
    auto names = visible_subcommands(app);
    auto near = diag::closest_match(first, names);
    return fmt::format(
        "mdesc: error: unknown subcommand '{}'{}\nRun 'mdesc --help' for the list of "
        "subcommands.\n",
        first, near ? fmt::format("; did you mean '{}'?", *near) : std::string());
  }
  std::string msg = what;
  // An unknown option: suggest the closest one of that subcommand.
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a.rfind("--", 0) != 0) continue;
    std::string name = a.substr(0, a.find('='));
    auto opts = long_options(sub ? *sub : app);
    if (std::find(opts.begin(), opts.end(), name) != opts.end()) continue;
    if (auto near = diag::closest_match(name, opts)) {
      msg = fmt::format("unknown option '{}'; did you mean '{}'?", name, *near);
      break;
    }
  }
  const std::string help = sub ? fmt::format("mdesc {} --help", sub->get_name()) : "mdesc --help";
  return fmt::format("mdesc: error: {}\nRun '{}' for usage and an example.\n", msg, help);
}

}  // namespace mdesc::cli
