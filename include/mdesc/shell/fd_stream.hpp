#pragma once
// Standard output as a stream buffer that remembers why a write failed: std::cout's own buffer
// only sets badbit, and by the time main() looks errno says something else. main() needs the
// reason to tell a closed pipe (quiet, man/mdesc.1) from a full disk (exit 2 with a message).

#include <streambuf>
#include <vector>

namespace mdesc::shell {

/// Writes all of `text` to `fd` without allocating: for the last message after std::bad_alloc,
/// when nothing else may work. Gives up quietly when a write fails.
void write_fixed(int fd, const char* text);

class FdOutBuf final : public std::streambuf {
 public:
  /// Buffers writes to `fd` (not owned) in `capacity` bytes.
  explicit FdOutBuf(int fd, std::size_t capacity = std::size_t{1} << 16);
  ~FdOutBuf() override;
  FdOutBuf(const FdOutBuf&) = delete;
  FdOutBuf& operator=(const FdOutBuf&) = delete;

  /// The errno of the first failed write, 0 while every write succeeded. After a failure every
  /// later write fails too, so that output never goes on with a hole in it.
  int error() const { return error_; }

 protected:
  int_type overflow(int_type c) override;
  int sync() override;
  std::streamsize xsputn(const char* s, std::streamsize n) override;

 private:
  bool flush_buffer();
  bool write_all(const char* data, std::size_t size);

  int fd_;
  std::vector<char> buf_;
  int error_ = 0;
};

}  // namespace mdesc::shell
