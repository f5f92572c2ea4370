#include "render_util.hpp"

#include <fmt/format.h>

#include <algorithm>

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

std::string printable(std::string_view text, std::size_t max_glyphs) {
  std::string out;
  out.reserve(text.size());
  std::size_t glyphs = 0;
  for (std::size_t i = 0; i < text.size();) {
    if (max_glyphs && glyphs == max_glyphs) {
      out += "...";
      break;
    }
    // Printable ASCII, most of any message or name, is copied a run at a time.
    if (const auto c = static_cast<unsigned char>(text[i]); c >= 0x20 && c < 0x7F) {
      std::size_t end = i + 1;
      const std::size_t budget = max_glyphs ? max_glyphs - glyphs : text.size();
      while (end < text.size() && end - i < budget) {
        const auto next = static_cast<unsigned char>(text[end]);
        if (next < 0x20 || next >= 0x7F) break;
        ++end;
      }
      out.append(text.substr(i, end - i));
      glyphs += end - i;
      i = end;
      continue;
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
