#pragma once
// Join plans for exact evaluation: a condition's top-level positive atoms become join
// literals, every other conjunct a filter evaluated exactly.

#include <vector>

#include "join.hpp"

namespace mdesc::ground {

struct ExactPlan {
  JoinPlan join;
  /// filters[id]: the conjuncts filter `id` checks (all must hold).
  std::vector<std::vector<NodeRef>> filters;
};

std::vector<const ObjectDomain*> slot_domains(const Task& task, const std::vector<Variable>& vars);

/// Appends the conjuncts of `ref` (flattening nested `and`, dropping `true`).
void add_conjuncts(const Task& task, NodeRef ref, std::vector<NodeRef>& out);

/// Plans the bindings of `required` slots that satisfy `condition` (kNoNode: true).
ExactPlan plan_exact(const Task& task, const std::vector<Variable>& vars, std::uint64_t required,
                     NodeRef condition);

}  // namespace mdesc::ground
