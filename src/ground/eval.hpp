#pragma once
// Evaluating condition nodes under a binding: exactly in a state, or "possibly" under the
// delete relaxation (for relaxed reachability).

#include <optional>
#include <vector>

#include "mdesc/ground/task.hpp"
#include "tables.hpp"

namespace mdesc::ground {

/// The geometry gates read: attribute values (per object and attribute, as in Task) and the
/// reachability model.
struct Geometry {
  const std::vector<std::optional<descriptor::AttributeValue>>* attributes = nullptr;
  std::size_t attribute_count = 0;
  const std::optional<world::ReachabilitySphere>* reachability = nullptr;
};

/// The point a gate tests for an attribute (m, frame W): a point itself, a frame's origin,
/// the midpoint of a line segment, the centre of a plane's parallelogram region.
Eigen::Vector3d gate_point_W(const descriptor::AttributeValue& v);

/// Steps a join may take (Task::max_work); spend() is false once they are used up.
struct WorkBudget {
  std::uint64_t used = 0;
  std::uint64_t limit = 0;  ///< 0: unlimited
  bool spend() { return limit == 0 || ++used <= limit; }
};

/// Thrown out of a join when its WorkBudget is spent; the grounder turns it into
/// GroundingLimitExceeded with the schema's name.
struct WorkBudgetSpent {};

class Evaluator {
 public:
  Evaluator(const Task& task, const TupleTable& atoms, const AtomSet& truth, Geometry geometry,
            WorkBudget* budget = nullptr)
      : task_(task), atoms_(atoms), truth_(truth), geometry_(geometry), budget_(budget) {}

  /// Exact truth in the state `truth`. Quantified slots of `binding` are used as scratch.
  bool holds(NodeRef node, std::uint32_t* binding) const;

  /// Delete-relaxed truth with `truth` = the reached atoms (a superset of the start state):
  /// positive atoms must be reached; negated atoms of fluent predicates are assumed possible;
  /// static atoms, equality and geometry are exact. `negated` evaluates (not node).
  bool possible(NodeRef node, std::uint32_t* binding, bool negated) const;

  /// Truth of a geometric gate node under a binding.
  bool gate(const CondNode& n, const std::uint32_t* binding) const;

  /// The atom of an atom node under a binding, if it was ever interned.
  std::optional<AtomId> find_atom(const CondNode& n, const std::uint32_t* binding) const;

 private:
  /// Whether `test()` holds for some assignment of the node's quantified slots k, k+1, ...
  template <class Test>
  bool any_assignment(const CondNode& n, std::uint32_t k, std::uint32_t* binding,
                      const Test& test) const {
    if (k == n.var_count) return test();
    const std::uint32_t slot = task_.var_slots[n.first_var + k];
    for (ObjectId o : task_.quantified_domain(n.first_var, k).objects) {
      // Nested quantifiers multiply: each step counts, so that 20^8 steps end in an error.
      if (budget_ && !budget_->spend()) throw WorkBudgetSpent{};
      binding[slot] = o;
      if (any_assignment(n, k + 1, binding, test)) return true;
    }
    return false;
  }

  const Task& task_;
  const TupleTable& atoms_;
  const AtomSet& truth_;
  Geometry geometry_;
  WorkBudget* budget_ = nullptr;
};

}  // namespace mdesc::ground
