#include "mdesc/ground/applicability.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "mdesc/ground/grounder.hpp"
#include "mdesc/ground/limits.hpp"
#include "mdesc/ground/task.hpp"
#include "mdesc/world/symbols.hpp"

namespace mdesc::ground {

std::size_t check_applicability(const syntax::Domain& domain, const world::World& world,
                                diag::DiagnosticEngine& engine, std::uint64_t budget) {
  return check_applicability(world::DomainSymbols(domain), world, engine, budget);
}

std::size_t check_applicability(const world::DomainSymbols& symbols, const world::World& world,
                                diag::DiagnosticEngine& engine, std::uint64_t budget) {
  const syntax::Domain& domain = symbols.model().domain();
  diag::DiagnosticEngine scratch;  // what grounding cannot take is not lint's finding
  const std::optional<Task> task = compile_task(symbols, world, scratch);
  if (!task || scratch.has_errors()) return 0;
  std::vector<SchemaId> never;
  try {
    never = never_applicable_schemas(*task, budget);
  } catch (const GroundingLimitExceeded&) {
    return 0;
  }
  std::size_t reported = 0;
  for (const syntax::Action& action : domain.actions) {
    const std::optional<SchemaId> schema = task->find_schema(action.name.text());
    if (!schema || std::find(never.begin(), never.end(), *schema) == never.end()) continue;
    diag::Diagnostic& d = engine.report(
        diag::DiagId::ActionNeverApplicable, action.name_range,
        fmt::format("action '{}' can never be applicable in this world", action.name.text()));
    d.note(
        "no combination of the world's objects satisfies its precondition, even with deletes "
        "ignored: check the types of its parameters and the facts it needs");
    ++reported;
  }
  return reported;
}

}  // namespace mdesc::ground
