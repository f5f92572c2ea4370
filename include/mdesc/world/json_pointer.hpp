#pragma once
// Finding a JSON pointer (RFC 6901) in the text it was parsed from, so that issues named by
// path ("/objects/2/attributes/roi") can also be shown at file:line:col with a caret.
// nlohmann-json keeps no positions of values; this scans the (already valid) text again.

#include <cstdint>
#include <optional>
#include <string_view>

namespace mdesc::world {

/// Byte ranges [begin, end) of a member's key (empty for array elements and the root) and of
/// its value, inside the text.
struct JsonSpan {
  std::uint32_t key_begin = 0, key_end = 0;
  std::uint32_t value_begin = 0, value_end = 0;
};

/// Locates `pointer` in `text` (valid JSON). Returns the deepest prefix of the pointer that
/// exists, so that a missing key is shown at its parent; nullopt only for invalid text.
std::optional<JsonSpan> locate_json_pointer(std::string_view text, std::string_view pointer);

}  // namespace mdesc::world
