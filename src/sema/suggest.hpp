#pragma once
// "Did you mean" in the form sema's messages use it.

#include <span>
#include <string>
#include <string_view>

namespace mdesc::sema {

/// "; did you mean 'x'?" when a candidate is close to `word` (diag::closest_match), else "".
std::string did_you_mean(std::string_view word, std::span<const std::string_view> candidates);

/// The same for ?variables: none for one-letter names, where every other one-letter
/// variable is "close" and the suggestion would be noise.
std::string did_you_mean_variable(std::string_view word,
                                  std::span<const std::string_view> candidates);

}  // namespace mdesc::sema
