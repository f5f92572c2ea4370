#pragma once
// "Did you mean" suggestions: the closest candidate by edit distance, if close enough.

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace mdesc::diag {

/// Damerau-Levenshtein (optimal string alignment) distance, case-insensitive.
std::size_t edit_distance(std::string_view a, std::string_view b);

/// The candidate closest to `word`, or nullopt when none is within a distance that a typo
/// explains (about a third of the word's length, at least 1, at most 3). Ties keep the first
/// candidate, so results are deterministic. An exact match is not a suggestion.
std::optional<std::string_view> closest_match(std::string_view word,
                                              std::span<const std::string_view> candidates);
std::optional<std::string> closest_match(std::string_view word,
                                         const std::vector<std::string>& candidates);

}  // namespace mdesc::diag
