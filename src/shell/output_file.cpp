#include "mdesc/shell/output_file.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <poll.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>

namespace mdesc::shell {
namespace {

using Clock = std::chrono::steady_clock;

/// MD0901 with `message` ("cannot write 'PATH': ...").
diag::Diagnostic unavailable(std::string message) {
  return diag::failure(diag::DiagId::FileUnavailable, std::move(message));
}

/// MD0901 "cannot write 'PATH': REASON".
diag::Diagnostic cannot_write(const std::string& path, const std::string& reason) {
  return unavailable(fmt::format("cannot write '{}': {}", path, reason));
}

/// Milliseconds left until `deadline`, at least 0.
int ms_left(Clock::time_point deadline) {
  const auto left =
      std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
  return left > 0 ? static_cast<int>(left) : 0;
}

/// Writes all of `text` to `fd`, which may be non-blocking: a full pipe is waited for with
/// poll() until `deadline`, so that a reader that stopped reading cannot hang mdesc. Returns 0
/// or the errno of the failure (ETIMEDOUT when the deadline passed).
int write_all(int fd, const std::string& text, Clock::time_point deadline) {
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n > 0) {
      done += static_cast<std::size_t>(n);
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 && errno == EAGAIN) {
      pollfd p{fd, POLLOUT, 0};
      const int left = ms_left(deadline);
      if (left == 0) return ETIMEDOUT;
      if (::poll(&p, 1, left) < 0 && errno != EINTR) return errno;
      continue;
    }
    return n < 0 ? errno : EIO;
  }
  return 0;
}

/// A device or a FIFO: written through, never replaced. A FIFO without a reader cannot be
/// opened for writing without blocking (ENXIO with O_NONBLOCK): retried until `deadline`.
diag::Status write_through(const std::string& path, const std::string& text,
                           Clock::time_point deadline) {
  int fd = -1;
  for (;;) {
    fd = ::open(path.c_str(), O_WRONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
    if (fd >= 0 || errno != ENXIO) break;
    if (ms_left(deadline) == 0) {
      return cannot_write(
          path, fmt::format("no process reads it (waited {} s)",
                            std::chrono::duration_cast<std::chrono::seconds>(kPeerWait).count()));
    }
    ::usleep(20'000);
  }
  if (fd < 0) return cannot_write(path, std::strerror(errno));
  int error = write_all(fd, text, deadline);
  if (::close(fd) != 0 && error == 0 && errno != EINTR) error = errno;
  if (error == ETIMEDOUT) return cannot_write(path, "its reader stopped reading");
  if (error != 0) return cannot_write(path, std::strerror(error));
  return {};
}

/// A regular file rewritten where it is: its inode, so its owner, mode and every hard link,
/// stay. Not atomic: a reader may see the file half written.
diag::Status write_in_place(const std::string& path, const std::string& text) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CLOEXEC | O_NOCTTY);
  if (fd < 0) return cannot_write(path, std::strerror(errno));
  // Truncated after the write, not before: a full disk then leaves the old tail, not nothing.
  int error = write_all(fd, text, Clock::now() + kPeerWait);
  if (error == 0 && ::ftruncate(fd, static_cast<off_t>(text.size())) != 0) error = errno;
  if (error == 0 && ::fsync(fd) != 0) error = errno;
  if (::close(fd) != 0 && error == 0 && errno != EINTR) error = errno;
  if (error != 0) return cannot_write(path, std::strerror(error));
  return {};
}

}  // namespace

diag::Status write_file_atomically(const std::string& path, const std::string& text) {
  namespace fs = std::filesystem;
  const Clock::time_point deadline = Clock::now() + kPeerWait;
  struct stat st {};
  const bool exists = ::stat(path.c_str(), &st) == 0;
  if (exists && S_ISDIR(st.st_mode)) return cannot_write(path, "it is a directory");
  // Renaming over /dev/null or a FIFO would replace the node itself (as root, for everyone).
  if (exists && !S_ISREG(st.st_mode)) return write_through(path, text, deadline);
  // A rename would give one name a new inode and leave the other names with the old text.
  if (exists && st.st_nlink > 1) return write_in_place(path, text);

  std::error_code ec;
  const fs::path target = exists ? fs::canonical(path, ec) : fs::absolute(path, ec);
  if (ec) return unavailable(fmt::format("cannot resolve '{}': {}", path, ec.message()));
  mode_t mode = 0;
  if (exists) {
    mode = st.st_mode & 07777;
  } else {
    const mode_t mask = ::umask(0);  // reading the umask means setting it; put it back
    ::umask(mask);
    mode = 0666 & ~mask;
  }
  std::string name = target.filename().string();
  name.insert(name.begin(), '.');
  name += ".mdesc-XXXXXX";
  std::string temp = (target.parent_path() / name).string();
  const int fd = ::mkstemp(temp.data());
  if (fd < 0)
    return unavailable(
        fmt::format("cannot create a temporary file beside '{}': {}", path, std::strerror(errno)));
  // The replacement belongs to the old file's owner and group (root running mdesc must not
  // take a user's file). When that is not allowed, the file is rewritten in place instead.
  if (exists && (st.st_uid != ::geteuid() || st.st_gid != ::getegid()) &&
      ::fchown(fd, st.st_uid, st.st_gid) != 0) {
    ::close(fd);
    ::unlink(temp.c_str());
    return write_in_place(path, text);
  }
  int saved = write_all(fd, text, deadline);
  // fchmod after fchown: a change of owner clears the set-user-ID bits.
  bool ok = saved == 0 && ::fsync(fd) == 0 && ::fchmod(fd, mode) == 0;
  if (saved == 0) saved = errno;
  ok = ::close(fd) == 0 && ok;
  if (!ok || ::rename(temp.c_str(), target.c_str()) != 0) {
    if (ok) saved = errno;
    ::unlink(temp.c_str());
    return cannot_write(path, std::strerror(saved));
  }
  return {};
}

}  // namespace mdesc::shell
