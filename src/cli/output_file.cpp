#include "output_file.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

namespace mdesc::cli {

std::string write_file_atomically(const std::string& path, const std::string& text) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path target = fs::exists(path, ec) ? fs::canonical(path, ec) : fs::absolute(path, ec);
  if (ec) return fmt::format("cannot resolve '{}': {}", path, ec.message());
  mode_t mode = 0;
  struct stat st {};
  if (::stat(target.c_str(), &st) == 0) {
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
    return fmt::format("cannot create a temporary file beside '{}': {}", path, std::strerror(errno));
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    done += static_cast<std::size_t>(n);
  }
  bool ok = done == text.size() && ::fsync(fd) == 0 && ::fchmod(fd, mode) == 0;
  int saved = errno;
  ok = ::close(fd) == 0 && ok;
  if (!ok || ::rename(temp.c_str(), target.c_str()) != 0) {
    if (ok) saved = errno;
    ::unlink(temp.c_str());
    return fmt::format("cannot write '{}': {}", path, std::strerror(saved));
  }
  return {};
}

}  // namespace mdesc::cli
