#include "mdesc/shell/fd_stream.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace mdesc::shell {

void write_fixed(int fd, const char* text) {
  for (std::size_t left = std::strlen(text); left > 0;) {
    const ssize_t n = ::write(fd, text, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return;
    text += n;
    left -= static_cast<std::size_t>(n);
  }
}

FdOutBuf::FdOutBuf(int fd, std::size_t capacity) : fd_(fd), buf_(capacity) {
  setp(buf_.data(), buf_.data() + buf_.size());
}

FdOutBuf::~FdOutBuf() { flush_buffer(); }

bool FdOutBuf::write_all(const char* data, std::size_t size) {
  if (error_ != 0) return false;
  while (size > 0) {
    const ssize_t n = ::write(fd_, data, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      error_ = n < 0 ? errno : EIO;
      return false;
    }
    data += n;
    size -= static_cast<std::size_t>(n);
  }
  return true;
}

bool FdOutBuf::flush_buffer() {
  const auto pending = static_cast<std::size_t>(pptr() - pbase());
  setp(buf_.data(), buf_.data() + buf_.size());
  return pending == 0 || write_all(buf_.data(), pending);
}

FdOutBuf::int_type FdOutBuf::overflow(int_type c) {
  if (!flush_buffer()) return traits_type::eof();
  if (traits_type::eq_int_type(c, traits_type::eof())) return traits_type::not_eof(c);
  *pptr() = traits_type::to_char_type(c);
  pbump(1);
  return c;
}

int FdOutBuf::sync() { return flush_buffer() ? 0 : -1; }

std::streamsize FdOutBuf::xsputn(const char* s, std::streamsize n) {
  const auto size = static_cast<std::size_t>(n);
  const auto room = static_cast<std::size_t>(epptr() - pptr());
  if (size <= room) {
    std::memcpy(pptr(), s, size);
    pbump(static_cast<int>(size));
    return n;
  }
  // Larger than what is left: the buffered part first, then the text itself unbuffered.
  if (!flush_buffer()) return 0;
  if (size < buf_.size()) {
    std::memcpy(pptr(), s, size);
    pbump(static_cast<int>(size));
    return n;
  }
  return write_all(s, size) ? n : 0;
}

}  // namespace mdesc::shell
