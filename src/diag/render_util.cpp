#include "render_util.hpp"

#include <algorithm>
#include <fmt/format.h>

namespace mdesc::diag::detail {

source::SourceRange clamp(const source::SourceManager& sm, source::SourceRange range) {
  if (!range.valid()) return range;
  auto size = static_cast<std::uint32_t>(sm.text(range.file).size());
  range.begin = std::min(range.begin, size);
  range.end = std::clamp(range.end, range.begin, size);
  return range;
}

Position position(const source::SourceManager& sm, source::FileId file, std::uint32_t offset) {
  auto size = static_cast<std::uint32_t>(sm.text(file).size());
  offset = std::min(offset, size);
  source::LineCol lc = sm.line_col({file, offset});
  return {lc.line, lc.column, offset};
}

std::uint32_t last_line(const source::SourceManager& sm, source::SourceRange range) {
  range = clamp(sm, range);
  std::uint32_t at = range.end > range.begin ? range.end - 1 : range.begin;
  return sm.line_col({range.file, at}).line;
}

CodePoint decode_utf8(std::string_view text, std::size_t at) {
  auto byte = [&](std::size_t i) { return static_cast<unsigned char>(text[i]); };
  unsigned char b0 = byte(at);
  if (b0 < 0x80) return {b0, 1};
  std::uint32_t length = 0;
  char32_t value = 0, min = 0;
  if ((b0 & 0xE0) == 0xC0) {
    length = 2, value = b0 & 0x1Fu, min = 0x80;
  } else if ((b0 & 0xF0) == 0xE0) {
    length = 3, value = b0 & 0x0Fu, min = 0x800;
  } else if ((b0 & 0xF8) == 0xF0) {
    length = 4, value = b0 & 0x07u, min = 0x10000;
  } else {
    return {0, 0};
  }
  if (at + length > text.size()) return {0, 0};
  for (std::uint32_t i = 1; i < length; ++i) {
    unsigned char b = byte(at + i);
    if ((b & 0xC0) != 0x80) return {0, 0};
    value = (value << 6) | (b & 0x3Fu);
  }
  if (value < min || value > 0x10FFFF || (value >= 0xD800 && value <= 0xDFFF)) return {0, 0};
  return {value, length};
}

bool is_unsafe(char32_t c) {
  return c < 0x20 || c == 0x7F || (c >= 0x80 && c <= 0x9F) || (c >= 0x200B && c <= 0x200F) ||
         (c >= 0x2028 && c <= 0x202E) || (c >= 0x2066 && c <= 0x2069) || c == 0xFEFF;
}

std::string printable(std::string_view text, std::size_t max_glyphs) {
  std::string out;
  std::size_t glyphs = 0;
  for (std::size_t i = 0; i < text.size();) {
    if (max_glyphs && glyphs == max_glyphs) {
      out += "...";
      break;
    }
    ++glyphs;
    CodePoint cp = decode_utf8(text, i);
    if (cp.length == 0) {
      out += fmt::format("<{:02X}>", static_cast<unsigned char>(text[i]));
      ++i;
      continue;
    }
    if (cp.value == '\n') {
      out += "\\n";
    } else if (cp.value == '\t') {
      out += "\\t";
    } else if (is_unsafe(cp.value)) {
      out += fmt::format("<U+{:04X}>", static_cast<std::uint32_t>(cp.value));
    } else {
      out.append(text.substr(i, cp.length));
    }
    i += cp.length;
  }
  return out;
}

std::string edit_words(std::string_view removed, std::string_view inserted, bool past_tense,
                       std::size_t max_glyphs) {
  const std::string_view suffix = past_tense ? "ed" : "";
  if (removed.empty()) return fmt::format("insert{} '{}'", suffix, printable(inserted, max_glyphs));
  if (inserted.empty())
    return fmt::format("remove{} '{}'", past_tense ? "d" : "", printable(removed, max_glyphs));
  return fmt::format("replace{} '{}' with '{}'", past_tense ? "d" : "",
                     printable(removed, max_glyphs), printable(inserted, max_glyphs));
}

}  // namespace mdesc::diag::detail
