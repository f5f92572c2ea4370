#pragma once
// Builds a grounding task from inline domain text and a JSON (or PDDL) world, for tests.

#include <gtest/gtest.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "mdesc/diag/render.hpp"
#include "mdesc/ground/grounder.hpp"
#include "mdesc/ground/task.hpp"
#include "mdesc/syntax/parser.hpp"
#include "mdesc/world/world.hpp"

namespace mdesc::testing {

struct Fixture {
  source::SourceManager sm;
  diag::DiagnosticEngine diags;
  syntax::ParsedFile domain;
  std::optional<world::World> world;
  std::vector<world::WorldIssue> issues;
  std::unique_ptr<world::DomainSymbols> symbols;
  std::optional<ground::Task> task;

  /// Everything reported so far, rendered (for failure messages).
  std::string rendered() {
    world::report_issues(sm, issues, diags);
    issues.clear();
    return diag::render_text(sm, diags.diagnostics());
  }
};

/// Parses `domain_text` and reads `world_text` (JSON when it starts with '{', else a PDDL
/// problem); validates; compiles unless `compile` is false.
inline std::unique_ptr<Fixture> load(const std::string& domain_text, const std::string& world_text,
                                     bool compile = true) {
  auto f = std::make_unique<Fixture>();
  const auto d = f->sm.add_buffer("domain.pddl", domain_text);
  f->domain = syntax::parse_file(f->sm, d, f->diags);
  if (!f->domain.domain) return f;
  f->symbols = std::make_unique<world::DomainSymbols>(*f->domain.domain);
  if (!world_text.empty() && world_text[0] == '{') {
    const auto w = f->sm.add_buffer("world.json", world_text);
    f->world = world::read_world_json(f->sm, w, f->issues);
  } else {
    const auto w = f->sm.add_buffer("problem.pddl", world_text);
    auto parsed = syntax::parse_file(f->sm, w, f->diags);
    if (parsed.problem)
      f->world = world::world_from_problem(
          std::shared_ptr<const syntax::Problem>(std::move(parsed.problem)), f->issues);
  }
  if (!f->world) return f;
  world::validate_world(*f->symbols, *f->world, f->issues);
  if (compile) f->task = ground::compile_task(*f->symbols, *f->world, f->diags);
  return f;
}

/// The grounded actions of a list, spelled and in order.
inline std::vector<std::string> spelled(const ground::Task& task,
                                        const ground::GroundActionList& list) {
  std::vector<std::string> out;
  for (auto a : list) out.push_back(ground::spell(task, a));
  return out;
}

}  // namespace mdesc::testing
