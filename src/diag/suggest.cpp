#include "mdesc/diag/suggest.hpp"

#include <algorithm>
#include <vector>

namespace mdesc::diag {
namespace {

// ASCII case folding: names in PDDL are ASCII (anything else is MD0004), and std::tolower
// would make the distance depend on the process's locale and cost a call per cell.
char fold(char c) { return c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c; }

std::size_t threshold(std::string_view word) {
  return std::clamp<std::size_t>(word.size() / 3, 1, 3);
}

/// Optimal-string-alignment distance of a and b if it is at most `limit`, else limit + 1.
/// Lint asks "is this candidate closer than the best so far" for every unknown name against
/// every declared one, so the common answer is "no": the rows stop as soon as every cell of
/// the last two exceeds what could still matter (a cell derives from the row before it, or
/// from the one before that plus one transposition), and rows of short names live on the
/// stack.
std::size_t bounded_distance(std::string_view a, std::string_view b, std::size_t limit) {
  const std::size_t n = a.size(), m = b.size();
  if ((n > m ? n - m : m - n) > limit) return limit + 1;
  constexpr std::size_t kStackRow = 64;
  std::size_t stack_rows[3][kStackRow + 1];
  std::vector<std::size_t> heap_rows;
  std::size_t *prev2 = stack_rows[0], *prev = stack_rows[1], *cur = stack_rows[2];
  if (m > kStackRow) {
    heap_rows.resize(3 * (m + 1));
    prev2 = heap_rows.data();
    prev = prev2 + (m + 1);
    cur = prev + (m + 1);
  }
  for (std::size_t j = 0; j <= m; ++j) prev[j] = prev2[j] = j;
  std::size_t prev_min = 0;
  for (std::size_t i = 1; i <= n; ++i) {
    const char ai = fold(a[i - 1]);
    cur[0] = i;
    std::size_t row_min = i;
    for (std::size_t j = 1; j <= m; ++j) {
      const char bj = fold(b[j - 1]);
      const std::size_t cost = ai == bj ? 0 : 1;
      std::size_t d = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + cost});
      if (i > 1 && j > 1 && ai == fold(b[j - 2]) && fold(a[i - 2]) == bj)
        d = std::min(d, prev2[j - 2] + 1);
      cur[j] = d;
      row_min = std::min(row_min, d);
    }
    if (row_min > limit && prev_min >= limit) return limit + 1;
    prev_min = row_min;
    std::swap(prev2, prev);
    std::swap(prev, cur);
  }
  return std::min(prev[m], limit + 1);
}

}  // namespace

std::size_t edit_distance(std::string_view a, std::string_view b) {
  return bounded_distance(a, b, std::max(a.size(), b.size()));
}

std::optional<std::string_view> closest_match(std::string_view word,
                                              std::span<const std::string_view> candidates) {
  std::optional<std::string_view> best;
  std::size_t best_d = threshold(word) + 1;
  for (auto c : candidates) {
    // Only a distance below the best so far matters: bounded_distance stops once it cannot be.
    const std::size_t d = bounded_distance(word, c, best_d - 1);
    if (d == 0) return std::nullopt;
    if (d < best_d) {
      best_d = d;
      best = c;
    }
  }
  return best;
}

std::optional<std::string> closest_match(std::string_view word,
                                         const std::vector<std::string>& candidates) {
  std::vector<std::string_view> views(candidates.begin(), candidates.end());
  auto r = closest_match(word, std::span<const std::string_view>(views));
  if (!r) return std::nullopt;
  return std::string(*r);
}

}  // namespace mdesc::diag
