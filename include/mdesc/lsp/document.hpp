#pragma once
// A text document as the editor holds it, and the mapping between byte offsets (what the
// rest of mdesc uses) and LSP positions: 0-based lines and columns in UTF-16 code units.
// Bytes that are not valid UTF-8 count as one code unit each (the editor shows U+FFFD).

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace mdesc::lsp {

struct Position {
  std::uint32_t line = 0;
  std::uint32_t character = 0;  ///< UTF-16 code units from the start of the line
  friend bool operator==(const Position&, const Position&) = default;
};

struct Range {
  Position start, end;
};

/// Text with a line table. Positions beyond a line's end, or lines beyond the last, are
/// clamped (to the line's end, or the text's end): an editor may be a keystroke ahead.
class TextBuffer {
 public:
  TextBuffer() { reindex(); }
  explicit TextBuffer(std::string text) : text_(std::move(text)) { reindex(); }

  const std::string& text() const { return text_; }
  void set_text(std::string text);
  /// Replaces [begin, end) (byte offsets, clamped and ordered) with `replacement`.
  void replace(std::uint32_t begin, std::uint32_t end, std::string_view replacement);

  std::uint32_t offset_of(Position p) const;
  Position position_of(std::uint32_t offset) const;
  Range range_of(std::uint32_t begin, std::uint32_t end) const {
    return {position_of(begin), position_of(end)};
  }
  std::size_t line_count() const { return line_starts_.size(); }
  /// UTF-16 length of `bytes` (as the editor would count them).
  static std::uint32_t utf16_length(std::string_view bytes);

 private:
  void reindex();
  /// The end of line `line`'s content (before "\n" or "\r\n").
  std::uint32_t line_end(std::size_t line) const;
  std::string text_;
  std::vector<std::uint32_t> line_starts_;
};

}  // namespace mdesc::lsp
