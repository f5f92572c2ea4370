#include <fmt/format.h>

#include "commands.hpp"

namespace mdesc::cli {

std::unique_ptr<CLI::App> make_app(RunState& state) {
  auto app =
      std::make_unique<CLI::App>("mdesc: author, check and run motion-descriptor domains", "mdesc");
  app->set_version_flag("--version", fmt::format("mdesc {}", MDESC_VERSION));
  app->require_subcommand(1);
  app->footer("Run 'mdesc SUBCOMMAND --help' for the options and an example of each subcommand.");
  // Subcommands, in the order --help lists them.
  setup_lint(*app, state);
  setup_fmt(*app, state);
  setup_init(*app, state);
  setup_ground(*app, state);
  setup_score(*app, state);
  setup_explain(*app, state);
  setup_eval(*app, state);
  setup_fit(*app, state);
  setup_simulate(*app, state);
  setup_live(*app, state);
  setup_lsp(*app, state);
  setup_schema(*app, state);
  setup_help(*app, state);
  setup_complete(*app, state);
  return app;
}

void setup_help(CLI::App& app, RunState& state) {
  auto* sub = app.add_subcommand("help", "Show the help of a subcommand");
  auto name = std::make_shared<std::string>();
  sub->add_option("SUBCOMMAND", *name, "Subcommand to describe")->type_name("SUBCOMMAND");
  sub->final_callback([&app, &state, name] {
    if (name->empty()) {
      state.io.out << app.help();
      return;
    }
    for (auto* s : app.get_subcommands({})) {
      if (s->get_name() == *name) {
        state.io.out << s->help();
        return;
      }
    }
    state.io.err << fmt::format("mdesc: error: unknown subcommand '{}'\n", *name);
    state.exit_code = kExitInput;
  });
}

}  // namespace mdesc::cli
