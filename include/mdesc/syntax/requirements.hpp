#pragma once
// The :requirements flags: the one list the parser checks a domain's flags against and the
// editor support offers for completion.

#include <string_view>

namespace mdesc::syntax {

struct RequirementFlag {
  std::string_view name;  ///< ":typing"
  /// Completion offers it: mdesc's dialect understands it (the others are only accepted).
  bool offered;
};

/// Every flag of PDDL 1.2 to 3.1 and mdesc's :motion-descriptors. The order is that of the
/// "did you mean" candidates.
inline constexpr RequirementFlag kRequirementFlags[] = {
    {":strips", true},
    {":typing", true},
    {":negative-preconditions", true},
    {":disjunctive-preconditions", true},
    {":equality", true},
    {":existential-preconditions", true},
    {":universal-preconditions", true},
    {":quantified-preconditions", true},
    {":conditional-effects", true},
    {":fluents", false},
    {":numeric-fluents", true},
    {":object-fluents", false},
    {":adl", true},
    {":durative-actions", false},
    {":duration-inequalities", false},
    {":continuous-effects", false},
    {":derived-predicates", true},
    {":timed-initial-literals", false},
    {":preferences", false},
    {":constraints", false},
    {":action-costs", true},
    {":motion-descriptors", true},
    {":domain-axioms", false},
    {":action-expansions", false},
    {":foreach-expansions", false},
    {":dag-expansions", false},
    {":subgoals-through-axioms", false},
    {":safety-constraints", false},
    {":expression-evaluation", false},
    {":open-world", false},
    {":true-negation", false},
    {":ucpop", false},
    {":non-deterministic", false},
    {":probabilistic-effects", false},
    {":rewards", false},
    {":mdp", false},
    {":time", false},
    {":numbers", false},
};

}  // namespace mdesc::syntax
