#pragma once
// A budget on grounding, so that a schema with a dozen parameters over many objects, or nested
// quantifiers in a precondition, ends in an error instead of exhausting memory or time.

#include <cstdint>
#include <stdexcept>
#include <string>

#include "mdesc/ground/task.hpp"

namespace mdesc::ground {

/// Work allowed per schema and query when the Grounder joins a precondition (and for the whole
/// relaxed-reachability fixpoint): grounded actions, bindings tried and quantifier steps, each
/// counting one. 0 (the default): unlimited. Process-wide, like a resource limit: the CLI sets
/// it once from `ground --max-actions` before grounding; the setting is atomic.
void set_max_work(std::uint64_t steps);
std::uint64_t max_work();

/// Grounding one schema took more than max_work(). what() names the schema, the limit and the
/// number of parameter combinations a full grounding would reach. Thrown out of the grounding
/// (Grounder::applicable(), reachable(), a recognize::Engine) only when a limit is set;
/// recognize::grounded_actions, what `mdesc ground` calls, returns it as an MD0803 failure.
class GroundingLimitExceeded : public std::runtime_error {
 public:
  GroundingLimitExceeded(const Task& task, SchemaId schema, std::uint64_t limit);
  const std::string& schema() const noexcept { return schema_; }
  /// Product of the parameters' domain sizes: the bindings a full grounding may reach.
  double combinations() const noexcept { return combinations_; }

 private:
  std::string schema_;
  double combinations_ = 1;
};

}  // namespace mdesc::ground
