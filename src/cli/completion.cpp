#include "completion.hpp"

#include <memory>
#include <string_view>

#include "commands.hpp"

namespace mdesc::cli {
namespace {

// The type names the help shows are what the shell module reads the file kinds from.
static_assert(std::string_view(kAnyFile) == shell::kAnyFileType);

shell::CliOption describe_option(const CLI::Option& o) {
  shell::CliOption c;
  for (const auto& s : o.get_snames()) c.names.push_back("-" + s);
  for (const auto& l : o.get_lnames()) c.names.push_back("--" + l);
  if (c.names.empty()) c.positional = o.get_name(true);
  c.description = o.get_description();
  c.takes_value = o.get_items_expected_max() > 0;  // flags expect 0 values
  c.repeatable = o.get_expected_max() > 1;
  shell::read_type_name(o.get_type_name(), c);
  return c;
}

std::vector<shell::CliOption> describe_options(const CLI::App& app) {
  std::vector<shell::CliOption> flags, positionals;
  for (const CLI::Option* o : app.get_options()) {
    if (o->get_group().empty()) continue;  // hidden
    shell::CliOption c = describe_option(*o);
    (c.positional.empty() ? flags : positionals).push_back(std::move(c));
  }
  flags.insert(flags.end(), positionals.begin(), positionals.end());
  return flags;
}

}  // namespace

shell::CliModel describe_cli(const CLI::App& app) {
  shell::CliModel m;
  m.root_options = describe_options(app);
  for (const CLI::App* sub : app.get_subcommands({})) {
    if (sub->get_group().empty()) continue;  // hidden
    m.commands.push_back({sub->get_name(), sub->get_description(), describe_options(*sub)});
  }
  return m;
}

void setup_complete(CLI::App& app, RunState& state) {
  auto which = std::make_shared<std::string>();
  auto* sub = app.add_subcommand("__complete", "Print a shell completion script");
  sub->group("");  // hidden: for packagers, not listed in --help
  sub->add_option("SHELL", *which, "bash, zsh or fish")
      ->required()
      ->check(CLI::IsMember({"bash", "zsh", "fish"}));
  sub->final_callback([&app, &state, which] {
    using shell::Shell;
    Shell s = *which == "zsh" ? Shell::kZsh : *which == "fish" ? Shell::kFish : Shell::kBash;
    state.io.out << shell::completion_script(describe_cli(app), s);
  });
}

}  // namespace mdesc::cli
