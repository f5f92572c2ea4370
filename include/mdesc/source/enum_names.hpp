#pragma once
// Names of enum values, as one table per enum: the value -> name function and the
// name -> value parser read the same pairs, so they cannot drift apart, and adding a value is
// one line. The tables are constexpr: no allocation, no static initialisation order.
//
// Example:
// ```
// enum class Colour { kRed, kGreen };
// constexpr auto kColourNames = source::enum_names<Colour>({"red", "green"}, "?");
// kColourNames.name_of(Colour::kGreen);  // "green"
// kColourNames.parse("red");             // Colour::kRed
// kColourNames.parse_folded("RED");      // Colour::kRed (ASCII case ignored)
// // Values named out of order, or twice (aliases a parser takes), as pairs:
// constexpr auto kWords = source::enum_names<Colour>(
//     {{Colour::kGreen, "green"}, {Colour::kGreen, "verde"}, {Colour::kRed, "red"}}, "");
// ```

#include <algorithm>
#include <array>
#include <cstddef>
#include <optional>
#include <string_view>

#include "mdesc/source/ascii.hpp"

namespace mdesc::source {

template <typename E>
struct EnumName {
  E value;
  std::string_view name;
};

template <typename E, std::size_t N>
struct EnumNames {
  /// In the order the names are listed; a value may appear more than once (aliases a parser
  /// takes: name_of gives the first).
  std::array<EnumName<E>, N> entries;
  /// What name_of gives a value the table lacks (one cast from a bad integer).
  std::string_view fallback;

  constexpr std::string_view name_of(E value) const {
    for (const auto& e : entries)
      if (e.value == value) return e.name;
    return fallback;
  }
  /// The value named exactly `name`.
  constexpr std::optional<E> parse(std::string_view name) const {
    for (const auto& e : entries)
      if (e.name == name) return e.value;
    return std::nullopt;
  }
  /// The value whose name equals `name` but for the case of ASCII letters.
  constexpr std::optional<E> parse_folded(std::string_view name) const {
    for (const auto& e : entries)
      if (e.name.size() == name.size() &&
          std::equal(name.begin(), name.end(), e.name.begin(),
                     [](char a, char b) { return fold_case(a) == fold_case(b); }))
        return e.value;
    return std::nullopt;
  }
};

/// The table of `entries` (the element type names the enum: enum_names<Colour>({...}, "?")).
template <typename E, std::size_t N>
constexpr EnumNames<E, N> enum_names(const EnumName<E> (&entries)[N], std::string_view fallback) {
  EnumNames<E, N> t{{}, fallback};
  for (std::size_t i = 0; i < N; ++i) t.entries[i] = entries[i];
  return t;
}

/// The table of an enum whose values are 0, 1, ... in the order they are declared: `names[i]`
/// names the value i, so the list reads as the enum does (where the enum has a count, check
/// it against entries.size()).
template <typename E, std::size_t N>
constexpr EnumNames<E, N> enum_names(const std::string_view (&names)[N],
                                     std::string_view fallback) {
  EnumNames<E, N> t{{}, fallback};
  for (std::size_t i = 0; i < N; ++i) t.entries[i] = {static_cast<E>(i), names[i]};
  return t;
}

}  // namespace mdesc::source
