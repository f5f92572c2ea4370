// Did-you-mean distances: the bounded distance that closest_match uses agrees with the plain
// dynamic programme on every pair, and the suggestions keep their rules (threshold, ties,
// exact matches, case).
#include "mdesc/diag/suggest.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <string>
#include <vector>

namespace mdesc::testing {
namespace {

// The optimal-string-alignment distance written the textbook way (full table, no bound).
std::size_t reference_distance(const std::string& a, const std::string& b) {
  auto fold = [](char c) { return c >= 'A' && c <= 'Z' ? static_cast<char>(c + 32) : c; };
  std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
  for (std::size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    for (std::size_t j = 1; j <= b.size(); ++j) {
      std::size_t cost = fold(a[i - 1]) == fold(b[j - 1]) ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && fold(a[i - 1]) == fold(b[j - 2]) && fold(a[i - 2]) == fold(b[j - 1]))
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  }
  return d[a.size()][b.size()];
}

TEST(DiagSuggest, KnownDistances) {
  EXPECT_EQ(diag::edit_distance("", ""), 0u);
  EXPECT_EQ(diag::edit_distance("abc", ""), 3u);
  EXPECT_EQ(diag::edit_distance("kitten", "sitting"), 3u);
  EXPECT_EQ(diag::edit_distance("perpendicular-to", "perpendicluar-to"), 1u);  // transposition
  EXPECT_EQ(diag::edit_distance("Graspable", "graspable"), 0u);                // case folds
}

TEST(DiagSuggest, BoundedSearchAgreesWithTheFullTable) {
  // Random words over a small alphabet (so that near misses and transpositions are common),
  // short and long (over the 64 cells kept on the stack).
  std::mt19937 rng(20261218);
  const std::string alphabet = "abcAB-";
  auto word = [&](std::size_t max_len) {
    std::string w(std::uniform_int_distribution<std::size_t>(0, max_len)(rng), 'a');
    for (char& c : w) c = alphabet[rng() % alphabet.size()];
    return w;
  };
  for (int round = 0; round < 3000; ++round) {
    const std::size_t max_len = round % 10 == 0 ? 90 : 9;
    std::string a = word(max_len), b = word(max_len);
    ASSERT_EQ(diag::edit_distance(a, b), reference_distance(a, b)) << a << " / " << b;
    // closest_match over a list: the first candidate at the smallest distance within the
    // threshold, computed here from the reference distances.
    std::vector<std::string> candidates;
    for (int k = 0; k < 6; ++k) candidates.push_back(word(max_len));
    std::optional<std::string> expected;
    std::size_t best = std::clamp<std::size_t>(a.size() / 3, 1, 3) + 1;
    bool exact = false;
    for (const std::string& c : candidates) {
      std::size_t d = reference_distance(a, c);
      if (d == 0) {
        exact = true;
        break;
      }
      if (d < best) {
        best = d;
        expected = c;
      }
    }
    if (exact) expected.reset();
    ASSERT_EQ(diag::closest_match(a, candidates), expected) << a;
  }
}

TEST(DiagSuggest, SuggestionRules) {
  const std::vector<std::string> names = {"graspable", "surface", "manipulator"};
  EXPECT_EQ(diag::closest_match("grasbable", names), std::optional<std::string>("graspable"));
  EXPECT_EQ(diag::closest_match("Surface", names), std::nullopt);  // an exact match (any case)
  EXPECT_EQ(diag::closest_match("xyz", names), std::nullopt);      // nothing near
  // Ties keep the first candidate.
  const std::vector<std::string> tied = {"bat", "cut"};
  EXPECT_EQ(diag::closest_match("cat", tied), std::optional<std::string>("bat"));
}

}  // namespace
}  // namespace mdesc::testing
