#pragma once
// UTF-8 decoding and the code points that must never reach a terminal as they are. Shared by
// the diagnostic renderers (which quote source text) and the command line's output filter
// (which escapes names and labels taken from domains, worlds and traces).

#include <cstddef>
#include <cstdint>
#include <string_view>

namespace mdesc::source {

/// One decoded UTF-8 sequence: `length` is 0 for a byte that does not start a valid
/// sequence (stray continuation, overlong form, surrogate, beyond U+10FFFF, truncated).
struct CodePoint {
  char32_t value = 0;
  std::uint32_t length = 0;
};
CodePoint decode_utf8(std::string_view text, std::size_t at);

/// Bytes a sequence starting with `lead` needs (1 to 4), or 0 when `lead` cannot start one.
std::uint32_t utf8_sequence_length(unsigned char lead);

/// True for the control characters: C0 (below U+0020), DEL and C1 (U+0080 to U+009F). Names
/// in domains, problems and worlds may hold none.
bool is_control(char32_t c);

/// True for code points that must not reach a terminal as they are: C0/C1 controls, DEL,
/// line/paragraph separators, zero-width and bidirectional controls (Trojan Source), BOM.
bool is_unsafe(char32_t c);

}  // namespace mdesc::source
