#pragma once
// Private to the live module: reads lines from a descriptor without blocking and without
// changing its flags (stdin is shared with the parent shell): poll() with a zero timeout,
// then one read() of what is there.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace mdesc::live::detail {

class FdLineReader {
 public:
  enum class Status : std::uint8_t { kIdle, kData, kEof, kError };

  explicit FdLineReader(int fd, std::size_t max_line = std::size_t{1} << 20);

  /// One non-blocking read of at most `max_bytes`. kData when bytes arrived.
  Status pump(std::size_t max_bytes = std::size_t{1} << 16);
  /// The next complete line (terminator and a trailing '\r' removed), valid until the next
  /// call; after kEof also the last unterminated line.
  std::optional<std::string_view> next_line();
  /// 1-based number of the line last returned.
  std::uint64_t line_number() const { return line_number_; }
  /// True when the line last returned was cut because it exceeded max_line.
  bool truncated() const { return truncated_; }
  int error_number() const { return errno_; }

 private:
  int fd_;
  std::size_t max_line_;
  std::string buf_;
  std::size_t start_ = 0;  // first unconsumed byte of buf_
  bool eof_ = false;
  bool truncated_ = false;
  bool skipping_ = false;  // inside an overlong line: drop bytes until its newline
  int errno_ = 0;
  std::uint64_t line_number_ = 0;
  std::string current_;
};

}  // namespace mdesc::live::detail
