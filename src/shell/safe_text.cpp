#include "mdesc/shell/safe_text.hpp"

#include <fmt/format.h>

#include "mdesc/source/utf8.hpp"

namespace mdesc::shell {
namespace {

bool is_plain(unsigned char b) { return (b >= 0x20 && b < 0x7F) || b == '\n' || b == '\t'; }

void escape_code_point(std::string& out, char32_t c) {
  switch (c) {
    case '\r':
      out += "\\r";
      return;
    case '\b':
      out += "\\b";
      return;
    case '\f':
      out += "\\f";
      return;
    default:
      fmt::format_to(std::back_inserter(out), "\\u{:04x}", static_cast<std::uint32_t>(c));
  }
}

void escape_byte(std::string& out, unsigned char b) {
  fmt::format_to(std::back_inserter(out), "\\x{:02x}", b);
}

/// Appends `text` to `out` escaped, up to the start of a UTF-8 sequence that `text` cuts off,
/// whose offset it returns (text.size() when nothing is left over).
std::size_t escape_into(std::string& out, std::string_view text) {
  std::size_t i = 0;
  while (i < text.size()) {
    std::size_t run = i;
    while (run < text.size() && is_plain(static_cast<unsigned char>(text[run]))) ++run;
    out.append(text.substr(i, run - i));
    i = run;
    if (i == text.size()) break;
    const auto b = static_cast<unsigned char>(text[i]);
    const std::uint32_t need = source::utf8_sequence_length(b);
    if (need > 1 && i + need > text.size()) {
      // Cut off: keep it when what is there could still be a valid start.
      bool could = true;
      for (std::size_t k = i + 1; k < text.size(); ++k)
        could = could && (static_cast<unsigned char>(text[k]) & 0xC0) == 0x80;
      if (could) return i;
    }
    const source::CodePoint cp = source::decode_utf8(text, i);
    if (cp.length == 0) {
      escape_byte(out, b);
      ++i;
    } else if (source::is_unsafe(cp.value)) {
      escape_code_point(out, cp.value);
      i += cp.length;
    } else {
      out.append(text.substr(i, cp.length));
      i += cp.length;
    }
  }
  return text.size();
}

}  // namespace

std::string escape_unsafe(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  const std::size_t rest = escape_into(out, text);
  for (std::size_t k = rest; k < text.size(); ++k)
    escape_byte(out, static_cast<unsigned char>(text[k]));
  return out;
}

diag::Diagnostic escape_unsafe(diag::Diagnostic failure) {
  failure.message = escape_unsafe(failure.message);
  for (diag::Note& n : failure.notes) n.message = escape_unsafe(n.message);
  return failure;
}

SafeTextBuf::~SafeTextBuf() { flush_pending(); }

bool SafeTextBuf::forward(std::string_view text) {
  return target_->sputn(text.data(), static_cast<std::streamsize>(text.size())) ==
         static_cast<std::streamsize>(text.size());
}

bool SafeTextBuf::flush_pending() {
  if (pending_.empty()) return true;
  scratch_.clear();
  for (char c : pending_) escape_byte(scratch_, static_cast<unsigned char>(c));
  pending_.clear();
  return forward(scratch_);
}

SafeTextBuf::int_type SafeTextBuf::overflow(int_type c) {
  if (traits_type::eq_int_type(c, traits_type::eof())) return traits_type::not_eof(c);
  const char ch = traits_type::to_char_type(c);
  return xsputn(&ch, 1) == 1 ? c : traits_type::eof();
}

std::streamsize SafeTextBuf::xsputn(const char* s, std::streamsize n) {
  std::string_view text(s, static_cast<std::size_t>(n));
  // The common case: plain text and nothing pending goes straight through.
  if (pending_.empty()) {
    std::size_t k = 0;
    while (k < text.size() && is_plain(static_cast<unsigned char>(text[k]))) ++k;
    if (k == text.size()) return forward(text) ? n : 0;
  }
  std::string joined;
  if (!pending_.empty()) {
    joined = std::move(pending_);
    pending_.clear();
    joined.append(text);
    text = joined;
  }
  scratch_.clear();
  const std::size_t rest = escape_into(scratch_, text);
  pending_.assign(text.substr(rest));
  return forward(scratch_) ? n : 0;
}

int SafeTextBuf::sync() {
  // A sequence still unfinished at a flush is not coming: write what there is, escaped.
  if (!flush_pending()) return -1;
  return target_->pubsync();
}

}  // namespace mdesc::shell
