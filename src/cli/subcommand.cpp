#include "subcommand.hpp"

#include "output_file.hpp"

namespace mdesc::cli {

void finish_subcommand(CLI::App* sub, RunState& state, const std::string& footer,
                       std::string& output, const std::string& what, RunFn run) {
  sub->footer(footer);
  add_output_option(sub, output, what);
  sub->final_callback([&state, &output, run = std::move(run)] {
    state.exit_code = run_with_output(output, state.io, run);
  });
}

void finish_subcommand(CLI::App* sub, RunState& state, const std::string& footer, RunFn run) {
  sub->footer(footer);
  sub->final_callback([&state, run = std::move(run)] { state.exit_code = run(state.io); });
}

}  // namespace mdesc::cli
