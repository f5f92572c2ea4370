#include "usage.hpp"

#include "mdesc/shell/usage.hpp"

namespace mdesc::cli {
namespace {

std::vector<std::string> long_options(const CLI::App& app) {
  std::vector<std::string> names;
  for (const auto* o : app.get_options())
    for (const auto& l : o->get_lnames()) names.push_back("--" + l);
  return names;
}

}  // namespace

std::string usage_error_message(const CLI::App& app, int argc, const char* const* argv,
                                const std::string& what) {
  shell::CommandWords words;
  words.root_options = long_options(app);
  for (const auto* s : app.get_subcommands({})) {
    words.subcommands.push_back(s->get_name());
    if (!s->get_group().empty()) words.visible.push_back(s->get_name());
    words.options[s->get_name()] = long_options(*s);
  }
  std::vector<std::string> args;
  for (int i = 1; i < argc; ++i) args.emplace_back(argv[i]);
  return shell::usage_error_message(words, args, what);
}

}  // namespace mdesc::cli
