#pragma once
// Relaxed reachability: a semi-naive Datalog fixpoint over the delete-relaxed task.

#include <span>

#include "eval.hpp"
#include "mdesc/ground/grounder.hpp"
#include "mdesc/ground/limits.hpp"

namespace mdesc::ground {

/// The grounded actions reachable from `start` (facts, no derived atoms) when deletes and
/// negative fluent conditions are ignored. With `require_effect`, only those with at least one
/// effect that can take place (an add, or a delete of a reachable atom, whose condition is
/// possible), as Fast Downward's translator keeps; without it, every action whose
/// precondition can hold. Sorted by action name, then arguments. `budget` is the work allowed
/// (limits.hpp; 0: unlimited).
GroundActionList relaxed_reachable(const Task& task, std::span<const GroundAtom> start,
                                   Geometry geometry, bool require_effect = true,
                                   std::uint64_t budget = max_work());

}  // namespace mdesc::ground
