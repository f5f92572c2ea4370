#pragma once
// The base protocol of LSP (JSON-RPC over a byte stream): each message is a header block
// ("Content-Length: N\r\n", optionally "Content-Type: ...\r\n", then "\r\n") followed by N
// bytes of JSON. The Framer cuts a stream fed in arbitrary pieces into message bodies; it
// never reads or writes anything itself.

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

#include "mdesc/diag/expected.hpp"

namespace mdesc::lsp {

/// Bodies above this are refused (the default of Framer): a client that sends one is broken
/// or hostile, and the server stops (`mdesc lsp` exits 1) rather than buffer it.
inline constexpr std::size_t kDefaultMaxContentLength = 64u << 20;  // 64 MiB

/// One unit cut from the stream: a body (the JSON text), or what was wrong with its header
/// (MD0902 BadDataFile: the stream is not in the form of the base protocol).
struct Frame {
  diag::Expected<std::string> body;
  /// The stream cannot be trusted any more (a body above the limit): the caller should stop.
  bool fatal = false;
};

class Framer {
 public:
  explicit Framer(std::size_t max_content_length = kDefaultMaxContentLength)
      : max_(max_content_length) {}

  /// Appends bytes read from the stream.
  void feed(std::string_view bytes) { buffer_.append(bytes); }
  /// The next complete body or error, if the bytes fed so far hold one. After a non-fatal
  /// header error the framer skips to the next "Content-Length:" header and goes on.
  std::optional<Frame> next();
  /// Bytes fed and not yet cut into frames.
  std::size_t pending() const { return buffer_.size() - start_; }

 private:
  std::optional<Frame> resync(std::string message);
  std::string buffer_;
  std::size_t start_ = 0;  ///< where the unread part of buffer_ begins
  std::size_t max_;
};

/// "Content-Length: N\r\n\r\n" + body.
std::string frame_message(std::string_view body);

}  // namespace mdesc::lsp
