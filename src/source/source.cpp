#include "mdesc/source/source.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <sys/stat.h>
#include <unistd.h>

namespace mdesc::source {

struct SourceManager::File {
  std::string name;
  std::shared_ptr<const std::string> text;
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

ReadResult SourceManager::read_file(const std::string& path) {
  ReadResult r;
  if (path == "-") {
    // Straight from descriptor 0, not through std::cin, whose buffer throws std::ios_failure
    // on a read error (a closed standard input): every error must become a ReadResult.
    std::string text;
    char buf[1 << 16];
    for (;;) {
      const ssize_t n = ::read(0, buf, sizeof buf);
      if (n > 0) {
        text.append(buf, static_cast<std::size_t>(n));
        continue;
      }
      if (n == 0) break;
      if (errno == EINTR) continue;
      r.error = ReadError::kIo;
      r.message = errno == EBADF ? "standard input is closed" : std::strerror(errno);
      return r;
    }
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
  return {line, loc.offset - f.line_starts[line - 1] + 1};
}

std::string_view SourceManager::line_text(FileId id, std::uint32_t line) const {
  const File& f = file(id);
  f.build_lines();
  if (line == 0 || line > f.line_starts.size()) return {};
  std::size_t b = f.line_starts[line - 1];
  std::size_t e = line < f.line_starts.size() ? f.line_starts[line] : f.text->size();
  std::string_view s(f.text->data() + b, e - b);
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

}  // namespace mdesc::source
