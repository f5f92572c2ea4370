#include "subcommand.hpp"

#include "mdesc/diag/render.hpp"
#include "mdesc/shell/safe_text.hpp"
#include "output_file.hpp"

namespace mdesc::cli {

int input_error(Io& io, const std::string& message) {
  io.err << "mdesc: error: " << message << '\n';
  return kExitInput;
}

int input_error(Io& io, const diag::Diagnostic& failure) {
  const source::SourceManager no_sources;
  io.err << "mdesc: " << diag::render_text(no_sources, shell::escape_unsafe(failure));
  return kExitInput;
}

CLI::Option* add_jobs_option(CLI::App* sub, unsigned& jobs, const std::string& help) {
  return sub->add_option("-j,--jobs", jobs, help)->check(CLI::Range(1u, 256u))->default_val(1);
}

void finish_subcommand(CLI::App* sub, RunState& state, std::string& output, const std::string& what,
                       RunFn run) {
  sub->footer(help_footer(sub->get_name()));
  add_output_option(sub, output, what);
  sub->final_callback([&state, &output, run = std::move(run)] {
    state.exit_code = run_with_output(output, state.io, run);
  });
}

void finish_subcommand(CLI::App* sub, RunState& state, RunFn run) {
  sub->footer(help_footer(sub->get_name()));
  sub->final_callback([&state, run = std::move(run)] { state.exit_code = run(state.io); });
}

}  // namespace mdesc::cli
