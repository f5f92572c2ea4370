#include "suggest.hpp"

#include <fmt/format.h>

#include "mdesc/diag/suggest.hpp"

namespace mdesc::sema {

std::string did_you_mean(std::string_view word, std::span<const std::string_view> candidates) {
  if (auto best = diag::closest_match(word, candidates))
    return fmt::format("; did you mean '{}'?", *best);
  return {};
}

}  // namespace mdesc::sema
