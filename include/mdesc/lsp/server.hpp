#pragma once
// `mdesc lsp`: a Language Server Protocol 3.17 server for PDDL domains and problems (.pddl)
// and JSON worlds (*.world.json). The Server is the protocol's state machine: it takes
// message bodies, answers through a sink, and lints changed documents when told that the
// input has been idle (tick). It never reads, writes, prints or exits by itself: the caller
// owns the stream (serve_stdio in stdio.hpp reads the descriptors `mdesc lsp` gives it with
// poll() and writes the answers), so tests and benchmarks drive it in process.
//
// Diagnostics come from the engine of `mdesc lint` (sema::parse_and_check, check_problem,
// world::validate_world), so the editor and the terminal always agree.

#include <chrono>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

namespace mdesc::lsp {

using Clock = std::chrono::steady_clock;

struct ServerOptions {
  /// A changed document is linted once no change to it arrived for this long.
  std::chrono::milliseconds debounce{5};
};

/// Receives each outgoing message body (JSON text, not yet framed).
using Sink = std::function<void(std::string body)>;

class Server {
 public:
  Server(ServerOptions options, Sink sink);
  ~Server();
  Server(const Server&) = delete;
  Server& operator=(const Server&) = delete;

  /// Handles one message body. Never throws: malformed input becomes an error response.
  void receive(std::string_view body, Clock::time_point now = Clock::now());
  /// Reports a framing error of the stream (a bad header) as a JSON-RPC parse error.
  void framing_error(std::string_view message);
  /// Lints and publishes every changed document whose debounce has run out by `now`.
  void tick(Clock::time_point now = Clock::now());
  /// When tick() has work next, if any.
  std::optional<Clock::time_point> next_deadline() const;

  /// True once the client sent `exit`: the caller stops and exits with exit_code().
  bool exit_requested() const;
  /// 0 when `shutdown` came before (the end was asked for), 1 otherwise (LSP 3.17).
  int exit_code() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace mdesc::lsp
