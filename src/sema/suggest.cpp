#include "suggest.hpp"

#include <fmt/format.h>

#include "mdesc/diag/suggest.hpp"

namespace mdesc::sema {

std::string did_you_mean(std::string_view word, std::span<const std::string_view> candidates) {
  if (auto best = diag::closest_match(word, candidates))
    return fmt::format("; did you mean '{}'?", *best);
  return {};
}

std::string did_you_mean_variable(std::string_view word,
                                  std::span<const std::string_view> candidates) {
  const std::size_t bare = word.size() - (word.starts_with('?') ? 1 : 0);
  return bare > 1 ? did_you_mean(word, candidates) : std::string();
}

}  // namespace mdesc::sema
