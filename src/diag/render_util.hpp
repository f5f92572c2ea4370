#pragma once
// Helpers shared by the renderers (text, JSON, SARIF) and the fix-it applier. Internal.

#include <cstdint>
#include <string>
#include <string_view>

#include "mdesc/diag/diagnostic.hpp"
#include "mdesc/source/source.hpp"
#include "mdesc/source/utf8.hpp"

namespace mdesc::diag::detail {

/// A range whose offsets are clamped to its file (begin <= end <= size), so that a
/// producer's off-by-one can never make a renderer read out of bounds.
source::SourceRange clamp(const source::SourceManager& sm, source::SourceRange range);

/// 1-based line, 1-based byte column and byte offset of `offset` in `file`.
struct Position {
  std::uint32_t line = 0;
  std::uint32_t column = 0;
  std::uint32_t offset = 0;
};
Position position(const source::SourceManager& sm, source::FileId file, std::uint32_t offset);

/// The line of the last byte of a non-empty range (a range ending right after a newline
/// ends on that newline's line), else the line of `begin`.
std::uint32_t last_line(const source::SourceManager& sm, source::SourceRange range);

using source::CodePoint;
using source::decode_utf8;
using source::is_unsafe;

/// Text safe to print on one terminal line: unsafe code points become `<U+XXXX>`, invalid
/// bytes `<XX>`, newline and tab `\n` and `\t`. At most `max_glyphs` characters are kept,
/// then "...". Used for messages and for quoting source text.
std::string printable(std::string_view text, std::size_t max_glyphs = 0);

/// "insert 'x'", "remove 'y'", "replace 'y' with 'x'" (past tense: "inserted ..."), with
/// both texts quoted through printable() and cut after `max_glyphs` characters.
std::string edit_words(std::string_view removed, std::string_view inserted, bool past_tense,
                       std::size_t max_glyphs = 60);

}  // namespace mdesc::diag::detail
