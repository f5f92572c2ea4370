// recognize::load_task: each stage stops the pipeline with its own LoadStage, leaves its
// findings in the diagnostics, and keeps the sources they point into.

#include "mdesc/recognize/load.hpp"

#include <gtest/gtest.h>

#include "mdesc/diag/render.hpp"

namespace mdesc::recognize {
namespace {

constexpr const char* kDomain = R"((define (domain d)
  (:requirements :strips :typing :motion-descriptors)
  (:types item manipulator - object)
  (:predicates (free ?m - manipulator) (held ?o - item))
  (:attributes (axis ?o - item) - line)
  (:action take
    :parameters (?o - item ?m - manipulator)
    :precondition (free ?m)
    :effect (and (held ?o) (not (free ?m)))
    :motion (direction-of ?o axis)))
)";

constexpr const char* kWorld = R"json({"domain": "d",
  "objects": [{"name": "cup", "type": "item",
               "attributes": {"axis": {"line": [[0.4, 0, 0], [0.4, 0, 0.1]]}}},
              {"name": "arm", "type": "manipulator"}],
  "init": ["(free arm)"]})json";

LoadResult load(const std::string& domain, const std::string& world, diag::DiagnosticEngine& diags,
                const LoadOptions& options = {}) {
  return load_task({"d.pddl", "w.world.json", "", domain, world}, diags, options);
}

TEST(LoadTask, ADomainAndAWorldGiveTheTaskAndTheModel) {
  diag::DiagnosticEngine diags;
  const LoadResult r = load(kDomain, kWorld, diags);
  ASSERT_TRUE(r.ok()) << diag::render_text(r.task->sm, diags.diagnostics());
  ASSERT_TRUE(r.task->task && r.task->model);
  EXPECT_EQ(r.task->domain().name.text(), "d");
  ASSERT_TRUE(r.task->task->find_schema("take"));
  EXPECT_TRUE(r.task->model->has_motion(*r.task->task->find_schema("take")));
  Engine engine(*r.task->task, *r.task->model, {});
  EXPECT_EQ(engine.feasible().size(), 1u);
}

TEST(LoadTask, EachStageStopsWithItsOwnStage) {
  struct Case {
    std::string domain, world;
    LoadStage stage;
  };
  const std::string problem = "(define (problem p) (:domain d) (:objects a - item) (:init))";
  std::string bad_domain = kDomain;
  bad_domain.replace(bad_domain.find("(held ?o)"), 9, "(holds ?o)");  // undeclared
  const std::string bad_world = std::string(kWorld).replace(std::string(kWorld).find("item"), 4,
                                                            "cupboard");  // no such type
  for (const Case& c : {Case{"(define (domain d)", kWorld, LoadStage::kDomainSyntax},
                        Case{problem, kWorld, LoadStage::kNotADomain},
                        Case{bad_domain, kWorld, LoadStage::kDomainInvalid},
                        Case{kDomain, bad_world, LoadStage::kWorldInvalid},
                        Case{kDomain, "{", LoadStage::kWorldInvalid}}) {
    diag::DiagnosticEngine diags;
    const LoadResult r = load(c.domain, c.world, diags);
    EXPECT_EQ(r.stage, c.stage) << c.domain << "\n" << c.world;
    EXPECT_FALSE(r.ok());
    ASSERT_TRUE(r.task);  // the sources the diagnostics point into
    if (c.stage != LoadStage::kNotADomain) {
      EXPECT_TRUE(diags.has_errors());
      // Every finding renders against the sources kept.
      EXPECT_NE(diag::render_text(r.task->sm, diags.diagnostics()).find("error"),
                std::string::npos);
    }
  }
}

TEST(LoadTask, AnUnreadableDomainSaysWhy) {
  diag::DiagnosticEngine diags;
  const LoadResult r =
      load_task({"/nonexistent/d.pddl", "/nonexistent/w.world.json", "", {}, {}}, diags);
  EXPECT_EQ(r.stage, LoadStage::kDomainUnreadable);
  EXPECT_FALSE(r.message.empty());
  EXPECT_FALSE(diags.has_errors());
}

TEST(LoadTask, TheDomainCheckWarningsAreKeptOnlyWhenAsked) {
  // `take` never uses a declared predicate `spare`: a hygiene warning (unused predicate).
  std::string domain = kDomain;
  domain.replace(domain.find("(held ?o - item))"), 17, "(held ?o - item) (spare ?o - item))");
  LoadOptions hygiene;
  hygiene.hygiene = true;
  diag::DiagnosticEngine with;
  ASSERT_TRUE(load(domain, kWorld, with, hygiene).ok());
  EXPECT_GT(with.warning_count(), 0u);
  hygiene.domain_warnings = false;
  diag::DiagnosticEngine without;
  ASSERT_TRUE(load(domain, kWorld, without, hygiene).ok());
  EXPECT_EQ(without.warning_count(), 0u);
}

TEST(LoadTask, TheModelIsBuiltOnlyWhenWanted) {
  LoadOptions options;
  options.build_model = false;
  diag::DiagnosticEngine diags;
  const LoadResult r = load(kDomain, kWorld, diags, options);
  ASSERT_TRUE(r.ok());
  EXPECT_TRUE(r.task->task);
  EXPECT_FALSE(r.task->model);
}

}  // namespace
}  // namespace mdesc::recognize
