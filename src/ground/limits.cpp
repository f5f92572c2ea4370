#include "mdesc/ground/limits.hpp"

#include <fmt/format.h>

#include <atomic>

namespace mdesc::ground {
namespace {

std::atomic<std::uint64_t> g_max_work{0};

double combinations_of(const Task& task, SchemaId s) {
  double n = 1;
  const Schema& schema = task.schemas[s];
  for (std::uint32_t i = 0; i < schema.param_count && i < schema.vars.size(); ++i)
    n *= static_cast<double>(task.domains[schema.vars[i].domain].objects.size());
  return n;
}

std::string limit_message(const Task& task, SchemaId s, std::uint64_t limit) {
  const Schema& schema = task.schemas[s];
  const bool quantified = schema.vars.size() > schema.param_count;
  return fmt::format(
      "grounding action '{}' takes more than {} steps (--max-actions): its {} parameter{} range "
      "over "
      "{:.4g} combinations{}",
      schema.name, limit, schema.param_count, schema.param_count == 1 ? "" : "s",
      combinations_of(task, s),
      quantified ? ", and its precondition quantifies over the objects for each of them" : "");
}

}  // namespace

void set_max_work(std::uint64_t steps) { g_max_work.store(steps, std::memory_order_relaxed); }
std::uint64_t max_work() { return g_max_work.load(std::memory_order_relaxed); }

GroundingLimitExceeded::GroundingLimitExceeded(const Task& task, SchemaId schema,
                                               std::uint64_t limit)
    : std::runtime_error(limit_message(task, schema, limit)),
      schema_(task.schemas[schema].name),
      combinations_(combinations_of(task, schema)) {}

}  // namespace mdesc::ground
