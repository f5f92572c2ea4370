#include "mdesc/lsp/stdio.hpp"

#include <fmt/format.h>
#include <poll.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdint>
#include <cstring>
#include <string_view>

namespace mdesc::lsp {
namespace {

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

}  // namespace

diag::Expected<int> serve_stdio(int in_fd, int out_fd, const StdioOptions& options) {
  bool output_gone = false;
  Server server(options.server, [&](std::string body) {
    if (!output_gone && !write_all(out_fd, frame_message(body))) output_gone = true;
  });
  Framer framer(options.max_message_bytes);
  std::string chunk(64 * 1024, '\0');
  while (!output_gone) {
    int timeout = -1;
    if (auto due = server.next_deadline()) {
      const auto wait = std::chrono::ceil<std::chrono::milliseconds>(*due - Clock::now());
      timeout = static_cast<int>(std::clamp<std::int64_t>(wait.count(), 0, 60000));
    }
    pollfd in{in_fd, POLLIN, 0};
    const int ready = ::poll(&in, 1, timeout);
    if (ready < 0 && errno == EINTR) continue;
    if (ready < 0)
      return diag::failure(diag::DiagId::FileUnavailable,
                           fmt::format("cannot wait for standard input: {}", std::strerror(errno)));
    if (ready == 0) {
      server.tick();
      continue;
    }
    const ssize_t n = ::read(in_fd, chunk.data(), chunk.size());
    if (n < 0 && (errno == EINTR || errno == EAGAIN)) continue;
    if (n <= 0) break;  // the client is gone (or closed our input): end as after `exit`
    framer.feed(std::string_view(chunk.data(), static_cast<std::size_t>(n)));
    while (auto frame = framer.next()) {
      if (frame->fatal)
        return diag::failure(frame->body.error().id,
                             frame->body.error().message + "; the server stops");
      if (!frame->body)
        server.framing_error(frame->body.error().message);
      else
        server.receive(*frame->body);
      if (server.exit_requested()) return server.exit_code();
    }
  }
  // End of input, or nobody reads our output any more, without `exit`: exit 0 only if the
  // client had asked to shut down.
  return server.exit_code();
}

}  // namespace mdesc::lsp
