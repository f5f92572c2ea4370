#include "mdesc/lsp/document.hpp"

#include <algorithm>

#include "mdesc/source/utf8.hpp"

namespace mdesc::lsp {
namespace {

/// Length in bytes of the UTF-8 sequence starting at `s[i]` and its UTF-16 length; an invalid
/// byte is one byte and one unit.
std::pair<std::uint32_t, std::uint32_t> utf8_step(std::string_view s, std::size_t i) {
  const std::uint32_t len = source::utf8_sequence_length(static_cast<unsigned char>(s[i]));
  if (len == 0 || i + len > s.size()) return {1, 1};
  for (std::uint32_t k = 1; k < len; ++k)
    if ((static_cast<unsigned char>(s[i + k]) & 0xC0) != 0x80) return {1, 1};
  return {len, len == 4 ? 2u : 1u};
}

}  // namespace

void TextBuffer::set_text(std::string text) {
  text_ = std::move(text);
  reindex();
}

void TextBuffer::replace(std::uint32_t begin, std::uint32_t end, std::string_view replacement) {
  const auto size = static_cast<std::uint32_t>(text_.size());
  begin = std::min(begin, size);
  end = std::min(std::max(end, begin), size);
  text_.replace(begin, end - begin, replacement);
  reindex();
}

void TextBuffer::reindex() {
  line_starts_.assign(1, 0);
  for (std::size_t i = 0; i < text_.size(); ++i)
    if (text_[i] == '\n') line_starts_.push_back(static_cast<std::uint32_t>(i + 1));
}

std::uint32_t TextBuffer::line_end(std::size_t line) const {
  std::uint32_t end = line + 1 < line_starts_.size() ? line_starts_[line + 1] - 1
                                                     : static_cast<std::uint32_t>(text_.size());
  if (line + 1 < line_starts_.size() && end > line_starts_[line] && text_[end - 1] == '\r') --end;
  return end;
}

std::uint32_t TextBuffer::offset_of(Position p) const {
  if (p.line >= line_starts_.size()) return static_cast<std::uint32_t>(text_.size());
  std::uint32_t at = line_starts_[p.line];
  const std::uint32_t end = line_end(p.line);
  std::uint32_t units = 0;
  while (at < end && units < p.character) {
    auto [bytes, u] = utf8_step(text_, at);
    if (units + u > p.character) break;  // inside a surrogate pair: stay before it
    at += bytes;
    units += u;
  }
  return at;
}

Position TextBuffer::position_of(std::uint32_t offset) const {
  offset = std::min(offset, static_cast<std::uint32_t>(text_.size()));
  auto it = std::upper_bound(line_starts_.begin(), line_starts_.end(), offset);
  const auto line = static_cast<std::uint32_t>(it - line_starts_.begin() - 1);
  std::uint32_t at = line_starts_[line], units = 0;
  while (at < offset) {
    auto [bytes, u] = utf8_step(text_, at);
    if (at + bytes > offset) break;  // inside a sequence: the character it belongs to
    at += bytes;
    units += u;
  }
  return {line, units};
}

std::uint32_t TextBuffer::utf16_length(std::string_view bytes) {
  std::uint32_t units = 0;
  for (std::size_t i = 0; i < bytes.size();) {
    auto [b, u] = utf8_step(bytes, i);
    i += b;
    units += u;
  }
  return units;
}

}  // namespace mdesc::lsp
