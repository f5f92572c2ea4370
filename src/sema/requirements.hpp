#pragma once
// Requirement flags and the features they enable, with the implications of the PDDL
// definitions (:adl enables :typing and friends, :quantified-preconditions both quantifiers).

#include <cstdint>
#include <span>
#include <string_view>

#include "mdesc/syntax/ast.hpp"

namespace mdesc::sema {

/// Language features that need a requirement flag.
enum class Feature : std::uint8_t {
  kTyping,
  kNegativePreconditions,
  kDisjunctivePreconditions,
  kEquality,
  kExistentialPreconditions,
  kUniversalPreconditions,
  kConditionalEffects,
  kNumericFluents,
  kActionCosts,
  kDurativeActions,
  kDerivedPredicates,
  kMotionDescriptors,
  kCount
};

/// The flag that enables `f` on its own, e.g. ":negative-preconditions".
std::string_view requirement_flag(Feature f);
/// What the feature is, for messages: "negative preconditions ('not' in a condition)".
std::string_view feature_description(Feature f);

/// The features enabled by a list of requirement flags.
class Requirements {
 public:
  void add(std::span<const syntax::Name> flags);
  bool has(Feature f) const { return (bits_ & bit(f)) != 0; }

 private:
  static std::uint32_t bit(Feature f) { return 1u << static_cast<unsigned>(f); }
  void enable(Feature f) { bits_ |= bit(f); }
  std::uint32_t bits_ = 0;
};

}  // namespace mdesc::sema
