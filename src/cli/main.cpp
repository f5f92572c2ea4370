// mdesc: a thin driver. Each subcommand lives in src/cli/<cmd>.cpp as
// setup_<cmd>(CLI::App&, RunState&), which parses into its options and runs run_<cmd>().

#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <new>

#include "commands.hpp"
#include "common.hpp"
#include "mdesc/shell/fd_stream.hpp"
#include "mdesc/shell/safe_text.hpp"
#include "usage.hpp"

namespace {

/// The run's exit code once standard output is flushed: a failed write (a full disk, a closed
/// descriptor) is exit 2 with a message; a closed pipe stays quiet (man/mdesc.1, CONVENTIONS).
int finish(int code, mdesc::shell::FdOutBuf& out) {
  std::cout.flush();
  const int e = out.error();
  if (e == 0 || e == EPIPE) return code;
  std::cerr << "mdesc: error: cannot write standard output: " << std::strerror(e) << '\n';
  return mdesc::cli::kExitInput;
}

}  // namespace

int main(int argc, char** argv) {
  // Broken pipe exits quietly (man/mdesc.1): writes fail with EPIPE instead of killing us,
  // and the streams' failbit stops further output.
  std::signal(SIGPIPE, SIG_IGN);
  std::ios::sync_with_stdio(false);
  // Every write to standard output is checked, through this buffer (see finish()).
  mdesc::shell::FdOutBuf out_buf(1);
  std::streambuf* const old_out = std::cout.rdbuf(&out_buf);
  struct RestoreOut {
    std::streambuf* old;
    ~RestoreOut() { std::cout.rdbuf(old); }
  } restore{old_out};

  // Everything printed passes the control-character filter (safe_text.hpp); the raw streams
  // write to the same buffers for mdesc's own colours and byte-exact source text.
  std::ostream raw_out(&out_buf);
  std::ostream raw_err(std::cerr.rdbuf());
  raw_err.setf(std::ios::unitbuf);
  mdesc::shell::SafeTextBuf safe_out(&out_buf);
  mdesc::shell::SafeTextBuf safe_err(std::cerr.rdbuf());
  std::streambuf* const old_err = std::cerr.rdbuf(&safe_err);
  std::cout.rdbuf(&safe_out);
  struct RestoreErr {
    std::streambuf* old;
    ~RestoreErr() {
      std::cerr.flush();
      std::cerr.rdbuf(old);
    }
  } restore_err{old_err};

  const char* no_color = std::getenv("NO_COLOR");
  const char* term = std::getenv("TERM");
  mdesc::cli::RunState state{mdesc::cli::Io{
      std::cout, std::cerr, ::isatty(1) == 1, ::isatty(2) == 1,
      (no_color && *no_color) || (term && std::strcmp(term, "dumb") == 0), &raw_out, &raw_err}};
  auto app_ptr = mdesc::cli::make_app(state);
  CLI::App& app = *app_ptr;
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return finish(app.exit(e, std::cout, std::cerr), out_buf);
  } catch (const CLI::CallForAllHelp& e) {
    return finish(app.exit(e, std::cout, std::cerr), out_buf);
  } catch (const CLI::CallForVersion& e) {
    return finish(app.exit(e, std::cout, std::cerr), out_buf);
  } catch (const CLI::ParseError& e) {
    // CLI11's own parse errors are usage errors: exit 2 (man/mdesc.1), in mdesc's own words.
    std::cerr << mdesc::cli::usage_error_message(app, argc, argv, e.what());
    return finish(mdesc::cli::kExitInput, out_buf);
  } catch (const std::bad_alloc&) {
    // The subcommands run inside parse(); an input too big for the memory limit ends here.
    mdesc::shell::write_fixed(
        2,
        "mdesc: error: out of memory (the input needs more than this process may allocate; "
        "see ulimit -v)\n");
    return mdesc::cli::kExitInput;
  } catch (const std::exception& e) {
    std::cerr << "mdesc: error: " << e.what() << '\n';
    return finish(mdesc::cli::kExitInput, out_buf);
  } catch (...) {
    mdesc::shell::write_fixed(2, "mdesc: error: unexpected exception\n");
    return mdesc::cli::kExitInput;
  }
  return finish(state.exit_code, out_buf);
}
