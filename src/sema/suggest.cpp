#include "suggest.hpp"

#include <fmt/format.h>

#include "mdesc/diag/suggest.hpp"
#include "mdesc/sema/domain_model.hpp"

namespace mdesc::sema {

const std::vector<std::string_view>& Suggester::names(NameKind kind) {
  auto& slot = names_[static_cast<std::size_t>(kind)];
  if (!slot) {
    switch (kind) {
      case NameKind::kType:
        slot = tables_.type_names();
        break;
      case NameKind::kPredicate:
        slot = tables_.predicate_names();
        break;
      case NameKind::kConstant:
        slot = tables_.constant_names();
        break;
      case NameKind::kFunction:
        slot = tables_.function_names();
        break;
      case NameKind::kAttribute:
        slot = tables_.attribute_names();
        break;
      case NameKind::kCount:
        slot.emplace();
        break;
    }
  }
  return *slot;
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
