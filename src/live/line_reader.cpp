#include "line_reader.hpp"

#include <poll.h>
#include <unistd.h>

#include <cerrno>

namespace mdesc::live::detail {

FdLineReader::FdLineReader(int fd, std::size_t max_line) : fd_(fd), max_line_(max_line) {}

FdLineReader::Status FdLineReader::pump(std::size_t max_bytes) {
  if (eof_) return Status::kEof;
  pollfd p{fd_, POLLIN, 0};
  const int rc = ::poll(&p, 1, 0);
  if (rc < 0) {
    if (errno == EINTR) return Status::kIdle;
    errno_ = errno;
    return Status::kError;
  }
  if (rc == 0) return Status::kIdle;
  if (p.revents & POLLNVAL) {
    errno_ = EBADF;
    return Status::kError;
  }
  // Compact before growing so the buffer stays about one read plus one partial line.
  if (start_ > 0) {
    buf_.erase(0, start_);
    start_ = 0;
  }
  const std::size_t old = buf_.size();
  buf_.resize(old + max_bytes);
  const ssize_t n = ::read(fd_, buf_.data() + old, max_bytes);
  if (n < 0) {
    buf_.resize(old);
    if (errno == EINTR || errno == EAGAIN) return Status::kIdle;
    errno_ = errno;
    return Status::kError;
  }
  buf_.resize(old + static_cast<std::size_t>(n));
  if (n == 0) {
    eof_ = true;
    return Status::kEof;
  }
  return Status::kData;
}

std::optional<std::string_view> FdLineReader::next_line() {
  for (;;) {
    const std::size_t nl = buf_.find('\n', start_);
    if (nl == std::string::npos) {
      const std::size_t pending = buf_.size() - start_;
      if (pending > max_line_ && !skipping_) {
        // Overlong: report its first max_line bytes once, then drop the rest of it.
        current_.assign(buf_, start_, max_line_);
        start_ = buf_.size();
        skipping_ = true;
        truncated_ = true;
        ++line_number_;
        return current_;
      }
      if (skipping_) {
        start_ = buf_.size();
        return std::nullopt;
      }
      if (eof_ && pending > 0) {
        current_.assign(buf_, start_, pending);
        start_ = buf_.size();
        truncated_ = false;
        ++line_number_;
        return current_;
      }
      return std::nullopt;
    }
    if (skipping_) {
      skipping_ = false;
      start_ = nl + 1;
      continue;
    }
    current_.assign(buf_, start_, nl - start_);
    start_ = nl + 1;
    if (!current_.empty() && current_.back() == '\r') current_.pop_back();
    truncated_ = false;
    ++line_number_;
    return current_;
  }
}

}  // namespace mdesc::live::detail
