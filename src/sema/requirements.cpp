#include "requirements.hpp"

namespace mdesc::sema {
namespace {

struct FeatureInfo {
  std::string_view flag;
  std::string_view description;
};

constexpr FeatureInfo kFeatures[] = {
    {":typing", "typed names ('- TYPE', :types)"},
    {":negative-preconditions", "negative preconditions ('not' in a condition)"},
    {":disjunctive-preconditions", "disjunctive preconditions ('or', 'imply')"},
    {":equality", "equality ('=' between objects)"},
    {":existential-preconditions", "existential preconditions ('exists')"},
    {":universal-preconditions", "universal preconditions ('forall' in a condition)"},
    {":conditional-effects", "conditional effects ('when', 'forall' in an effect)"},
    {":numeric-fluents", "numeric fluents (:functions, numeric conditions and effects)"},
    {":action-costs", "action costs ('increase (total-cost)')"},
    {":durative-actions", "durative actions (:durative-action)"},
    {":derived-predicates", "derived predicates (:derived)"},
    {":motion-descriptors", "motion descriptors (:motion, :attributes)"},
};
static_assert(std::size(kFeatures) == static_cast<std::size_t>(Feature::kCount));

}  // namespace

std::string_view requirement_flag(Feature f) { return kFeatures[static_cast<int>(f)].flag; }
std::string_view feature_description(Feature f) {
  return kFeatures[static_cast<int>(f)].description;
}

void Requirements::add(std::span<const syntax::Name> flags) {
  for (const auto& name : flags) {
    std::string_view k = name.key();
    for (std::size_t i = 0; i < std::size(kFeatures); ++i)
      if (k == kFeatures[i].flag) enable(static_cast<Feature>(i));
    if (k == ":adl") {
      for (Feature f :
           {Feature::kTyping, Feature::kNegativePreconditions, Feature::kDisjunctivePreconditions,
            Feature::kEquality, Feature::kExistentialPreconditions,
            Feature::kUniversalPreconditions, Feature::kConditionalEffects})
        enable(f);
    } else if (k == ":quantified-preconditions") {
      enable(Feature::kExistentialPreconditions);
      enable(Feature::kUniversalPreconditions);
    } else if (k == ":fluents") {
      enable(Feature::kNumericFluents);
    } else if (k == ":timed-initial-literals" || k == ":duration-inequalities" ||
               k == ":continuous-effects") {
      enable(Feature::kDurativeActions);
    }
  }
}

}  // namespace mdesc::sema
