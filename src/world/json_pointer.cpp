#include "mdesc/world/json_pointer.hpp"

#include <charconv>
#include <string>

namespace mdesc::world {
namespace {

class Scanner {
 public:
  explicit Scanner(std::string_view text) : text_(text) {}

  void skip_ws() {
    while (pos_ < text_.size() && (text_[pos_] == ' ' || text_[pos_] == '\t' ||
                                   text_[pos_] == '\n' || text_[pos_] == '\r'))
      ++pos_;
  }
  bool at(char c) const { return pos_ < text_.size() && text_[pos_] == c; }
  bool done() const { return pos_ >= text_.size(); }
  std::size_t pos() const { return pos_; }
  void advance() { ++pos_; }

  // Reads a string token starting at '"' and returns its decoded contents (\uXXXX escapes
  // other than ASCII are kept raw: keys of the world format are ASCII).
  bool read_string(std::string& out) {
    if (!at('"')) return false;
    ++pos_;
    out.clear();
    while (pos_ < text_.size() && text_[pos_] != '"') {
      char c = text_[pos_++];
      if (c == '\\' && pos_ < text_.size()) {
        const char e = text_[pos_++];
        switch (e) {
          case 'n':
            c = '\n';
            break;
          case 't':
            c = '\t';
            break;
          case 'r':
            c = '\r';
            break;
          case 'b':
            c = '\b';
            break;
          case 'f':
            c = '\f';
            break;
          case 'u':
            if (pos_ + 4 <= text_.size()) {
              unsigned code = 0;
              const char* first = text_.data() + pos_;
              if (std::from_chars(first, first + 4, code, 16).ptr != first + 4) return false;
              pos_ += 4;
              if (code < 0x80) {
                c = static_cast<char>(code);
                break;
              }
              out += "\\u";
              out += text_.substr(pos_ - 4, 4);
              continue;
            }
            return false;
          default:
            c = e;  // \" \\ \/
        }
      }
      out += c;
    }
    if (!at('"')) return false;
    ++pos_;
    return true;
  }

  // Skips one value of any kind without recursion (depth is the input's to choose).
  bool skip_value() {
    skip_ws();
    std::size_t depth = 0;
    std::string scratch;
    do {
      if (done()) return false;
      const char c = text_[pos_];
      if (c == '"') {
        if (!read_string(scratch)) return false;
      } else if (c == '{' || c == '[') {
        ++depth;
        ++pos_;
      } else if (c == '}' || c == ']') {
        if (depth == 0) return false;
        --depth;
        ++pos_;
      } else if (c == ',' || c == ':' || c == ' ' || c == '\t' || c == '\n' || c == '\r') {
        if (depth == 0) return false;
        ++pos_;
      } else {
        // Scalar: number, true, false, null.
        while (pos_ < text_.size() && text_[pos_] != ',' && text_[pos_] != '}' &&
               text_[pos_] != ']' && text_[pos_] != ' ' && text_[pos_] != '\n' &&
               text_[pos_] != '\t' && text_[pos_] != '\r')
          ++pos_;
      }
    } while (depth > 0);
    return true;
  }

 private:
  std::string_view text_;
  std::size_t pos_ = 0;
};

// Decodes one reference token: ~1 -> '/', ~0 -> '~'.
std::string decode_token(std::string_view token) {
  std::string out;
  for (std::size_t i = 0; i < token.size(); ++i) {
    if (token[i] == '~' && i + 1 < token.size() && (token[i + 1] == '0' || token[i + 1] == '1')) {
      out += token[i + 1] == '1' ? '/' : '~';
      ++i;
    } else {
      out += token[i];
    }
  }
  return out;
}

}  // namespace

std::optional<JsonSpan> locate_json_pointer(std::string_view text, std::string_view pointer) {
  Scanner s(text);
  s.skip_ws();
  JsonSpan span;
  span.value_begin = static_cast<std::uint32_t>(s.pos());
  {
    Scanner probe = s;
    if (!probe.skip_value()) return std::nullopt;
    span.value_end = static_cast<std::uint32_t>(probe.pos());
  }
  std::size_t cursor = 0;
  while (cursor < pointer.size() && pointer[cursor] == '/') {
    std::size_t next = pointer.find('/', cursor + 1);
    if (next == std::string_view::npos) next = pointer.size();
    const std::string token = decode_token(pointer.substr(cursor + 1, next - cursor - 1));
    cursor = next;
    bool found = false;
    std::string key;
    // The value at the scanner becomes the span found (with its key's, for an object member).
    auto take = [&](std::uint32_t key_begin, std::uint32_t key_end) {
      Scanner probe = s;
      if (!probe.skip_value()) return false;
      span = {key_begin, key_end, static_cast<std::uint32_t>(s.pos()),
              static_cast<std::uint32_t>(probe.pos())};
      found = true;
      return true;
    };
    // Steps over the value at the scanner and the comma after it.
    auto skip_element = [&] {
      if (!s.skip_value()) return false;
      s.skip_ws();
      if (s.at(',')) s.advance();
      s.skip_ws();
      return true;
    };
    if (s.at('{')) {
      s.advance();
      s.skip_ws();
      while (!s.done() && !s.at('}')) {
        const auto key_begin = static_cast<std::uint32_t>(s.pos());
        if (!s.read_string(key)) return span;
        const auto key_end = static_cast<std::uint32_t>(s.pos());
        s.skip_ws();
        if (!s.at(':')) return span;
        s.advance();
        s.skip_ws();
        if (key == token) {
          if (!take(key_begin, key_end)) return span;
          break;
        }
        if (!skip_element()) return span;
      }
    } else if (s.at('[')) {
      std::size_t index = 0;
      const bool numeric = !token.empty() && token.size() < 10 &&
                           token.find_first_not_of("0123456789") == std::string::npos;
      if (numeric) std::from_chars(token.data(), token.data() + token.size(), index);
      s.advance();
      s.skip_ws();
      for (std::size_t i = 0; numeric && !s.done() && !s.at(']'); ++i) {
        if (i == index) {
          if (!take(0, 0)) return span;
          break;
        }
        if (!skip_element()) return span;
      }
    }
    if (!found) return span;
  }
  return span;
}

}  // namespace mdesc::world
