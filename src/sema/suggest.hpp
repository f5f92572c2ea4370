#pragma once
// "Did you mean" in the form sema's messages use it, within a budget.
//
// Each suggestion compares the word with every candidate. A file with thousands of the same
// mistake among thousands of names would make that quadratic, so a check run gives at most
// kSuggestionBudget suggestions (the first ones in the file, deterministically), as compilers
// limit their typo corrections; the diagnostics themselves are all still reported.
// The budget is kSuggestionBudget (check.hpp), per table build and per check run.

#include <array>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "mdesc/sema/check.hpp"

namespace mdesc::sema {

class DomainModel;

/// The declaration tables whose names can be suggested.
enum class NameKind : std::uint8_t { kType, kPredicate, kConstant, kFunction, kAttribute, kCount };

class Suggester {
 public:
  explicit Suggester(const DomainModel& tables) : tables_(tables) {}

  /// "; did you mean 'x'?" when a declared name of `kind` is close to `word`, else "". The
  /// list of names is built on first use: call only once that table is complete.
  std::string did_you_mean(std::string_view word, NameKind kind);
  /// The same among explicit candidates.
  std::string did_you_mean(std::string_view word, std::span<const std::string_view> candidates);
  /// The name behind a did-you-mean, for the fix-it that writes it: the declared name of
  /// `kind` (or the candidate) closest to `word`, within the same budget.
  std::optional<std::string_view> closest(std::string_view word, NameKind kind);
  std::optional<std::string_view> closest(std::string_view word,
                                          std::span<const std::string_view> candidates);
  /// For ?variables: none for one-letter names, where every other one-letter variable is
  /// "close" and the suggestion would be noise.
  std::string did_you_mean_variable(std::string_view word,
                                    std::span<const std::string_view> candidates);
  /// The names of a table (cached).
  const std::vector<std::string_view>& names(NameKind kind);

 private:
  const DomainModel& tables_;
  std::array<std::optional<std::vector<std::string_view>>,
             static_cast<std::size_t>(NameKind::kCount)>
      names_;
  std::size_t left_ = kSuggestionBudget;
};

}  // namespace mdesc::sema
