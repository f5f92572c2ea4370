#pragma once
// Source files and locations. Locations are byte offsets; line/column are computed
// only when something is rendered (clang's SourceManager design).

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace mdesc::source {

/// Index of a file in a SourceManager. 0 is "no file".
using FileId = std::uint32_t;
inline constexpr FileId kNoFile = 0;

/// A byte offset inside one file.
struct SourceLoc {
  FileId file = kNoFile;
  std::uint32_t offset = 0;
  bool valid() const { return file != kNoFile; }
  friend bool operator==(const SourceLoc&, const SourceLoc&) = default;
};

/// Half-open byte range [begin, end) inside one file.
struct SourceRange {
  FileId file = kNoFile;
  std::uint32_t begin = 0;
  std::uint32_t end = 0;
  bool valid() const { return file != kNoFile; }
  SourceLoc start() const { return {file, begin}; }
  friend bool operator==(const SourceRange&, const SourceRange&) = default;
};

/// Joins two ranges of the same file into the smallest range covering both.
SourceRange join(SourceRange a, SourceRange b);

/// 1-based line and column; column counts bytes (as GCC and clang do by default).
struct LineCol {
  std::uint32_t line = 0;
  std::uint32_t column = 0;
};

/// Why a file could not be read.
enum class ReadError { kNone, kNotFound, kIsDirectory, kPermission, kIo, kTooLarge };

/// Result of reading a file: either a FileId or an error with a human message.
struct ReadResult {
  FileId file = kNoFile;
  ReadError error = ReadError::kNone;
  std::string message;  ///< e.g. "No such file or directory"
  bool ok() const { return error == ReadError::kNone; }
};

/// Owns the text of every file read in one run. Never prints.
class SourceManager {
 public:
  SourceManager();
  ~SourceManager();
  SourceManager(const SourceManager&) = delete;
  SourceManager& operator=(const SourceManager&) = delete;

  /// Adds a buffer under a display name ("<stdin>" for standard input).
  FileId add_buffer(std::string name, std::string text);
  /// Adds a piece of a file that is not kept whole (a streamed trace): `text` holds lines
  /// `first_line`, `first_line` + 1, ... of the file `name`, and line_col / line_text count
  /// lines as the file does.
  FileId add_excerpt(std::string name, std::string text, std::uint32_t first_line);
  /// Reads a file from disk; "-" reads standard input.
  ReadResult read_file(const std::string& path);

  std::string_view text(FileId file) const;
  /// The same text, shared: holders (a parsed file's names) keep it alive past this manager.
  std::shared_ptr<const std::string> shared_text(FileId file) const;
  const std::string& name(FileId file) const;
  std::string_view text(SourceRange range) const;

  /// Line and column of an offset (binary search over a lazily built line table).
  LineCol line_col(SourceLoc loc) const;
  /// The full text of line `line` (1-based, as the file counts them) without its terminator ("\n"
  /// or "\r\n").
  std::string_view line_text(FileId file, std::uint32_t line) const;
  std::size_t file_count() const { return files_.size(); }

 private:
  struct File;
  const File& file(FileId id) const;
  std::vector<std::unique_ptr<File>> files_;
};

/// The range of line `line` of `file` from byte column `column` (1-based; 0 = the whole line)
/// to the line's end: what a diagnostic about a line, or a place on it, points at.
SourceRange line_range(const SourceManager& sm, FileId file, std::size_t line,
                       std::size_t column = 0);

}  // namespace mdesc::source
