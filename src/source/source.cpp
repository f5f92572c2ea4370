#include "mdesc/source/source.hpp"

#include <fcntl.h>
#include <poll.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace mdesc::source {
namespace {

/// What a pipe, a FIFO or a device may hold: no domain or world comes near it, and /dev/zero
/// must end in an error rather than in all the memory there is.
constexpr std::size_t kMaxStreamBytes = std::size_t{64} << 20;
/// How long a FIFO may stay silent (no writer, or a writer that writes nothing).
constexpr int kStreamWaitMs = 10'000;

/// Reads `fd` (a pipe, a FIFO, a device; possibly non-blocking) to its end into `text`.
/// Waits at most kStreamWaitMs for each chunk. Returns false with `r` set on failure.
bool read_stream(int fd, std::string& text, ReadResult& r) {
  char buf[1 << 16];
  for (;;) {
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n > 0) {
      if (text.size() + static_cast<std::size_t>(n) > kMaxStreamBytes) {
        r.error = ReadError::kTooLarge;
        r.message = "more than 64 MiB from a pipe or device";
        return false;
      }
      text.append(buf, static_cast<std::size_t>(n));
      continue;
    }
    if (n == 0) return true;
    if (errno == EINTR) continue;
    if (errno == EAGAIN) {
      // A FIFO without a writer (or a silent one): wait, but not forever.
      pollfd p{fd, POLLIN, 0};
      const int rc = ::poll(&p, 1, kStreamWaitMs);
      if (rc == 0) {
        r.error = ReadError::kIo;
        r.message = "nothing to read for 10 s (a FIFO that no process writes?)";
        return false;
      }
      if (rc < 0 && errno != EINTR) break;
      continue;
    }
    break;
  }
  r.error = ReadError::kIo;
  r.message = errno == EBADF ? "standard input is closed" : std::strerror(errno);
  return false;
}

}  // namespace

struct SourceManager::File {
  std::string name;
  std::shared_ptr<const std::string> text;
  std::uint32_t first_line = 1;  // the number of the text's first line (an excerpt's is later)
  mutable std::vector<std::uint32_t> line_starts;  // built on first use

  void build_lines() const {
    if (!line_starts.empty()) return;
    line_starts.push_back(0);
    const std::string_view t = *text;
    for (std::size_t i = t.find('\n'); i != std::string_view::npos; i = t.find('\n', i + 1))
      line_starts.push_back(static_cast<std::uint32_t>(i + 1));
  }
};

SourceRange join(SourceRange a, SourceRange b) {
  if (!a.valid()) return b;
  if (!b.valid() || a.file != b.file) return a;
  return {a.file, std::min(a.begin, b.begin), std::max(a.end, b.end)};
}

SourceManager::SourceManager() = default;
SourceManager::~SourceManager() = default;

FileId SourceManager::add_buffer(std::string name, std::string text) {
  auto f = std::make_unique<File>();
  f->name = std::move(name);
  f->text = std::make_shared<const std::string>(std::move(text));
  files_.push_back(std::move(f));
  return static_cast<FileId>(files_.size());
}

FileId SourceManager::add_excerpt(std::string name, std::string text, std::uint32_t first_line) {
  const FileId id = add_buffer(std::move(name), std::move(text));
  files_.back()->first_line = std::max<std::uint32_t>(first_line, 1);
  return id;
}

ReadResult SourceManager::read_file(const std::string& path) {
  ReadResult r;
  if (path == "-") {
    // Straight from descriptor 0, not through std::cin, whose buffer throws std::ios_failure
    // on a read error (a closed standard input): every error must become a ReadResult.
    std::string text;
    if (!read_stream(0, text, r)) return r;
    r.file = add_buffer("<stdin>", std::move(text));
    return r;
  }
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) {
    r.error = errno == EACCES ? ReadError::kPermission : ReadError::kNotFound;
    r.message = std::strerror(errno);
    return r;
  }
  if (S_ISDIR(st.st_mode)) {
    r.error = ReadError::kIsDirectory;
    r.message = "is a directory";
    return r;
  }
  if (!S_ISREG(st.st_mode)) {
    // A FIFO opened without O_NONBLOCK waits for a writer forever; read_stream waits a while.
    const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
    if (fd < 0) {
      r.error = errno == EACCES ? ReadError::kPermission : ReadError::kIo;
      r.message = std::strerror(errno);
      return r;
    }
    std::string text;
    bool ok = true;
    if (S_ISFIFO(st.st_mode)) {
      // No writer yet: read() would say end of file at once. Wait for data or a hang-up.
      pollfd p{fd, POLLIN, 0};
      int rc = 0;
      while ((rc = ::poll(&p, 1, kStreamWaitMs)) < 0 && errno == EINTR) {
      }
      if (rc == 0) {
        r.error = ReadError::kIo;
        r.message = "a FIFO that no process writes (waited 10 s)";
        ok = false;
      }
    }
    ok = ok && read_stream(fd, text, r);
    ::close(fd);
    if (!ok) return r;
    r.file = add_buffer(path, std::move(text));
    return r;
  }
  // Offsets are 32-bit; refuse files that cannot be addressed rather than wrap.
  if (st.st_size > 0xFFFFFFF0LL) {
    r.error = ReadError::kTooLarge;
    r.message = "file too large (over 4 GiB)";
    return r;
  }
  std::FILE* fp = std::fopen(path.c_str(), "rb");
  if (!fp) {
    r.error = errno == EACCES ? ReadError::kPermission : ReadError::kIo;
    r.message = std::strerror(errno);
    return r;
  }
  std::string text;
  text.reserve(static_cast<std::size_t>(st.st_size));  // one buffer, not doubling copies
  char buf[1 << 16];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, fp)) > 0) text.append(buf, n);
  bool failed = std::ferror(fp) != 0;
  std::fclose(fp);
  if (failed) {
    r.error = ReadError::kIo;
    r.message = "read error";
    return r;
  }
  r.file = add_buffer(path, std::move(text));
  return r;
}

const SourceManager::File& SourceManager::file(FileId id) const {
  if (id == kNoFile || id > files_.size()) throw std::out_of_range("mdesc: bad FileId");
  return *files_[id - 1];
}

std::string_view SourceManager::text(FileId id) const { return *file(id).text; }
std::shared_ptr<const std::string> SourceManager::shared_text(FileId id) const {
  return file(id).text;
}
const std::string& SourceManager::name(FileId id) const { return file(id).name; }

std::string_view SourceManager::text(SourceRange range) const {
  std::string_view t = text(range.file);
  auto b = std::min<std::size_t>(range.begin, t.size());
  auto e = std::min<std::size_t>(std::max(range.end, range.begin), t.size());
  return t.substr(b, e - b);
}

LineCol SourceManager::line_col(SourceLoc loc) const {
  const File& f = file(loc.file);
  f.build_lines();
  auto it = std::upper_bound(f.line_starts.begin(), f.line_starts.end(), loc.offset);
  auto line = static_cast<std::uint32_t>(it - f.line_starts.begin());
  return {line + f.first_line - 1, loc.offset - f.line_starts[line - 1] + 1};
}

std::string_view SourceManager::line_text(FileId id, std::uint32_t line) const {
  const File& f = file(id);
  f.build_lines();
  if (line < f.first_line) return {};
  line -= f.first_line - 1;
  if (line > f.line_starts.size()) return {};
  std::size_t b = f.line_starts[line - 1];
  std::size_t e = line < f.line_starts.size() ? f.line_starts[line] : f.text->size();
  std::string_view s(f.text->data() + b, e - b);
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

SourceRange line_range(const SourceManager& sm, FileId file, std::size_t line, std::size_t column) {
  const std::string_view text = sm.text(file);
  const std::string_view l = sm.line_text(file, static_cast<std::uint32_t>(line));
  // A line the file does not have: its start (an empty range at offset 0 of an empty text).
  auto begin = l.data() ? static_cast<std::uint32_t>(l.data() - text.data()) : 0U;
  auto end = static_cast<std::uint32_t>(begin + l.size());
  if (column > 0 && column <= l.size()) begin += static_cast<std::uint32_t>(column - 1);
  return {file, begin, std::max(end, begin)};
}

}  // namespace mdesc::source
