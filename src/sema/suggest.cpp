#include "suggest.hpp"

#include <fmt/format.h>

#include <array>

#include "mdesc/diag/suggest.hpp"
#include "mdesc/sema/domain_model.hpp"

namespace mdesc::sema {

const std::vector<std::string_view>& Suggester::names(NameKind kind) {
  // The model's name list of each kind, in NameKind order.
  using NameList = std::vector<std::string_view> (DomainModel::*)() const;
  static constexpr std::array<NameList, static_cast<std::size_t>(NameKind::kCount)> kLists{
      &DomainModel::type_names, &DomainModel::predicate_names, &DomainModel::constant_names,
      &DomainModel::function_names, &DomainModel::attribute_names};
  const auto k = static_cast<std::size_t>(kind);
  if (!names_[k]) names_[k] = (tables_.*kLists[k])();
  return *names_[k];
}

std::string Suggester::did_you_mean(std::string_view word, NameKind kind) {
  if (left_ == 0) return {};
  return did_you_mean(word, names(kind));
}

std::string Suggester::did_you_mean(std::string_view word,
                                    std::span<const std::string_view> candidates) {
  if (auto best = closest(word, candidates)) return fmt::format("; did you mean '{}'?", *best);
  return {};
}

std::optional<std::string_view> Suggester::closest(std::string_view word, NameKind kind) {
  if (left_ == 0) return std::nullopt;
  return closest(word, names(kind));
}

std::optional<std::string_view> Suggester::closest(std::string_view word,
                                                   std::span<const std::string_view> candidates) {
  if (left_ == 0 || candidates.empty()) return std::nullopt;
  --left_;
  return diag::closest_match(word, candidates);
}

std::string Suggester::did_you_mean_variable(std::string_view word,
                                             std::span<const std::string_view> candidates) {
  const std::size_t bare = word.size() - (word.starts_with('?') ? 1 : 0);
  return bare > 1 ? did_you_mean(word, candidates) : std::string();
}

}  // namespace mdesc::sema
