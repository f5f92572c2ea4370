// `mdesc lsp`: the language server (src/lsp) on standard input and output. This file owns the
// stream: it reads with poll(), so that changed documents are linted once the input has been
// idle for the debounce time, and writes the framed answers.
//
// The loop: wait for input, at most until the next document is due; read what is there and
// hand every complete message to the server; when the wait times out (no input for the
// debounce time), lint and publish what is due. A burst of keystrokes is thus linted once,
// after it, and a lint never delays reading a message that is already waiting.

#include <fmt/format.h>
#include <poll.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <memory>
#include <ostream>

#include "commands.hpp"
#include "mdesc/lsp/framing.hpp"
#include "mdesc/lsp/server.hpp"

namespace mdesc::cli {
namespace {

struct LspOptions {
  bool stdio = false;  ///< accepted for editors that pass --stdio; stdio is the only transport
  int debounce_ms = 5;
  std::size_t max_message_mib = 64;
};

/// Writes all of `bytes` to `fd`; false when the other side is gone.
bool write_all(int fd, std::string_view bytes) {
  while (!bytes.empty()) {
    const ssize_t n = ::write(fd, bytes.data(), bytes.size());
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    bytes.remove_prefix(static_cast<std::size_t>(n));
  }
  return true;
}

int run_lsp(const LspOptions& o, Io& io) {
  bool output_gone = false;
  lsp::ServerOptions options;
  options.debounce = std::chrono::milliseconds(o.debounce_ms);
  lsp::Server server(options, [&](std::string body) {
    if (!output_gone && !write_all(1, lsp::frame_message(body))) output_gone = true;
  });
  lsp::Framer framer(o.max_message_mib << 20);
  std::string chunk(64 * 1024, '\0');
  while (!output_gone) {
    int timeout = -1;
    if (auto due = server.next_deadline()) {
      const auto wait = std::chrono::ceil<std::chrono::milliseconds>(*due - lsp::Clock::now());
      timeout = static_cast<int>(std::clamp<std::int64_t>(wait.count(), 0, 60000));
    }
    pollfd in{0, POLLIN, 0};
    const int ready = ::poll(&in, 1, timeout);
    if (ready < 0 && errno == EINTR) continue;
    if (ready < 0) {
      io.err << fmt::format("mdesc: error: cannot wait for standard input: {}\n",
                            std::strerror(errno));
      return kExitFindings;
    }
    if (ready == 0) {
      server.tick();
      continue;
    }
    const ssize_t n = ::read(0, chunk.data(), chunk.size());
    if (n < 0 && (errno == EINTR || errno == EAGAIN)) continue;
    if (n <= 0) break;  // the client is gone (or closed our input): end as after `exit`
    framer.feed(std::string_view(chunk.data(), static_cast<std::size_t>(n)));
    while (auto frame = framer.next()) {
      if (frame->fatal) {
        io.err << "mdesc: error: " << frame->error << "; the server stops\n";
        return kExitFindings;
      }
      if (!frame->error.empty())
        server.framing_error(frame->error);
      else
        server.receive(frame->body);
      if (server.exit_requested()) return server.exit_code();
    }
  }
  // End of input, or nobody reads our output any more, without `exit`: exit 0 only if the
  // client had asked to shut down.
  return server.exit_code();
}

}  // namespace

void setup_lsp(CLI::App& app, RunState& state) {
  auto o = std::make_shared<LspOptions>();
  auto* sub = app.add_subcommand("lsp", "Run the language server for editors (LSP on stdio)");
  sub->add_flag("--stdio", o->stdio, "Talk LSP on standard input and output (the only transport)");
  sub->add_option("--debounce-ms", o->debounce_ms,
                  "Lint a changed document once no change came for this long (ms)")
      ->type_name("MS")
      ->check(CLI::Range(0, 5000).description(""))
      ->default_str("5");
  sub->add_option("--max-message-mib", o->max_message_mib,
                  "Refuse messages above this size and stop (exit 1)")
      ->type_name("MIB")
      ->check(CLI::Range(1, 1024).description(""))
      ->default_str("64");
  sub->footer(
      "Examples:\n"
      "  mdesc lsp                    (started by the editor; see docs/editors.md)\n"
      "  nvim: vim.lsp.start({name = 'mdesc', cmd = {'mdesc', 'lsp'}})\n"
      "\n"
      "Serves .pddl domains and problems and *.world.json worlds: diagnostics as in mdesc lint,\n"
      "quick fixes, hover, completion, definition, references, rename, symbols, formatting\n"
      "as in mdesc fmt, and semantic tokens. Exit status (LSP 3.17): 0 after shutdown and\n"
      "exit, 1 when the input ends or exit comes without shutdown, or on a message above\n"
      "--max-message-mib.");
  sub->final_callback([o, &state] { state.exit_code = run_lsp(*o, state.io); });
}

}  // namespace mdesc::cli
