#pragma once
// The language server on a pair of descriptors the caller owns (`mdesc lsp` passes standard
// input and output). It reads with poll(), so that changed documents are linted once the input
// has been idle for the debounce time, and writes the framed answers.
//
// The loop: wait for input, at most until the next document is due; read what is there and
// hand every complete message to the server; when the wait times out (no input for the
// debounce time), lint and publish what is due. A burst of keystrokes is thus linted once,
// after it, and a lint never delays reading a message that is already waiting.

#include <cstddef>
#include <string>

#include "mdesc/diag/expected.hpp"
#include "mdesc/lsp/framing.hpp"
#include "mdesc/lsp/server.hpp"

namespace mdesc::lsp {

struct StdioOptions {
  ServerOptions server;
  /// A message above this stops the server (exit 1).
  std::size_t max_message_bytes = kDefaultMaxContentLength;
};

/// Serves until the client sends `exit`, closes `in_fd`, or stops reading `out_fd` (a write
/// fails: SIGPIPE must be ignored). Reads from `in_fd` and writes to `out_fd`, nothing else.
/// Returns the server's exit code (LSP 3.17: 0 after shutdown and exit), or why the server
/// stopped on its own: the input cannot be waited for (MD0901 FileUnavailable), a message
/// above the limit (MD0902 BadDataFile); `mdesc lsp` then exits 1.
diag::Expected<int> serve_stdio(int in_fd, int out_fd, const StdioOptions& options);

}  // namespace mdesc::lsp
