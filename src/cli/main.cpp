// mdesc: a thin driver. Each subcommand lives in src/cli/<cmd>.cpp as
// setup_<cmd>(CLI::App&, RunState&), which parses into its options and runs run_<cmd>().

#include <CLI/CLI.hpp>
#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <unistd.h>

#include "commands.hpp"
#include "usage.hpp"
#include "common.hpp"

int main(int argc, char** argv) {
  // Broken pipe exits quietly (cli.md): writes fail with EPIPE instead of killing us,
  // and the streams' failbit stops further output.
  std::signal(SIGPIPE, SIG_IGN);
  std::ios::sync_with_stdio(false);

  const char* no_color = std::getenv("NO_COLOR");
  const char* term = std::getenv("TERM");
  mdesc::cli::RunState state{mdesc::cli::Io{std::cout, std::cerr, ::isatty(1) == 1,
                                            ::isatty(2) == 1,
                                            (no_color && *no_color) ||
                                                (term && std::strcmp(term, "dumb") == 0)}};
  auto app_ptr = mdesc::cli::make_app(state);
  CLI::App& app = *app_ptr;
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e, std::cout, std::cerr);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e, std::cout, std::cerr);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e, std::cout, std::cerr);
  } catch (const CLI::ParseError& e) {
    // CLI11's own parse errors are usage errors: exit 2 (cli.md), in mdesc's own words.
    std::cerr << mdesc::cli::usage_error_message(app, argc, argv, e.what());
    return mdesc::cli::kExitInput;
  }
  std::cout.flush();
  return state.exit_code;
}
