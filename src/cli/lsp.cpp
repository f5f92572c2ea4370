// `mdesc lsp`: the language server (src/lsp) on standard input and output; the loop that
// reads, debounces and writes is lsp::serve_stdio (mdesc/lsp/stdio.hpp).

#include <chrono>
#include <memory>
#include <ostream>

#include "commands.hpp"
#include "mdesc/lsp/stdio.hpp"
#include "subcommand.hpp"

namespace mdesc::cli {
namespace {

struct LspOptions {
  bool stdio = false;  ///< accepted for editors that pass --stdio; stdio is the only transport
  int debounce_ms = 5;
  std::size_t max_message_mib = 64;
};

int run_lsp(const LspOptions& o, Io& io) {
  lsp::StdioOptions options;
  options.server.debounce = std::chrono::milliseconds(o.debounce_ms);
  options.max_message_bytes = o.max_message_mib << 20;
  const diag::Expected<int> served = lsp::serve_stdio(0, 1, options);
  if (!served) input_error(io, served.error());
  return served ? *served : 1;
}

}  // namespace

void setup_lsp(CLI::App& app, RunState& state) {
  auto [o, sub] = add_subcommand<LspOptions>(app, "lsp");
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
  finish_subcommand(sub, state, [o](Io& io) { return run_lsp(*o, io); });
}

}  // namespace mdesc::cli
