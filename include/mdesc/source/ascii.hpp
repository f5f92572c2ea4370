#pragma once
// Case folding of PDDL names: ASCII letters only, whatever the locale (PDDL names are ASCII;
// other bytes are kept as they are). The one definition every module compares names with.

#include <string>
#include <string_view>

namespace mdesc::source {

/// Lower-cases an ASCII letter; any other byte is returned unchanged.
constexpr char fold_case(char c) {
  return c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c;
}

/// `s` with its ASCII letters lower-cased: the key a name is looked up by.
inline std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = fold_case(c);
  return out;
}

}  // namespace mdesc::source
