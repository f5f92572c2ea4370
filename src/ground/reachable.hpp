#pragma once
// Relaxed reachability: a semi-naive Datalog fixpoint over the delete-relaxed task.

#include <span>

#include "eval.hpp"
#include "mdesc/ground/grounder.hpp"

namespace mdesc::ground {

/// The grounded actions reachable from `start` (facts, no derived atoms) when deletes and
/// negative fluent conditions are ignored, keeping only those with at least one effect that
/// can take place (an add, or a delete of a reachable atom, whose condition is possible).
/// Sorted by action name, then arguments.
GroundActionList relaxed_reachable(const Task& task, std::span<const GroundAtom> start,
                                   Geometry geometry);

}  // namespace mdesc::ground
