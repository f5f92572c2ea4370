#include "mdesc/trace/text_fields.hpp"

#include <fmt/format.h>

#include <cmath>

#include "mdesc/source/enum_names.hpp"

namespace mdesc::trace {
namespace {

// The characters JSON strings write with a short escape; other control bytes take \u.
constexpr auto kJsonEscapes =
    source::enum_names<char>({{'"', "\\\""}, {'\\', "\\\\"}, {'\n', "\\n"}, {'\t', "\\t"}}, "");

}  // namespace

std::string json_number(double v) {
  if (!std::isfinite(v)) return "null";
  return fmt::format("{}", v);
}

std::string json_value(double v) {
  if (!std::isfinite(v)) return "null";
  if (v == 0) return "0";  // no "-0"
  return fmt::format("{:.6g}", v);
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string json_string(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (const std::string_view escape = kJsonEscapes.name_of(c); !escape.empty())
      out += escape;
    else if (static_cast<unsigned char>(c) < 0x20)
      out += fmt::format("\\u{:04x}", c);
    else
      out += c;
  }
  return out + "\"";
}

}  // namespace mdesc::trace
