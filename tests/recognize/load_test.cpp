// recognize::load_task: each stage stops the pipeline with its own LoadStage, leaves its
// findings in the diagnostics, and keeps the sources they point into.

#include "mdesc/recognize/load.hpp"

#include <gtest/gtest.h>

#include "mdesc/diag/render.hpp"
#include "mdesc/syntax/parser.hpp"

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

TEST(LoadTask, SemaWorldAndGroundReadTheOneModelTheCheckBuilt) {
  diag::DiagnosticEngine diags;
  const LoadResult r = load(kDomain, kWorld, diags);
  ASSERT_TRUE(r.ok()) << diag::render_text(r.task->sm, diags.diagnostics());
  ASSERT_TRUE(r.task->domain_model && r.task->symbols);
  // World validation and the compile read the view; the view presents the check's model.
  EXPECT_EQ(&r.task->symbols->model(), r.task->domain_model.get());
  EXPECT_EQ(&r.task->domain_model->domain(), &r.task->domain());
  // What the check resolved is what the task holds: the one :motion call, on ?o's axis.
  const auto calls = r.task->domain_model->motion_calls(0);
  ASSERT_EQ(calls.size(), 1u);
  const auto& motion = r.task->task->schemas[*r.task->task->find_schema("take")].motion;
  ASSERT_EQ(motion.size(), 1u);
  EXPECT_EQ(motion[0].object, (ground::Term{calls[0].object.index, true}));
  EXPECT_EQ(motion[0].attribute, *r.task->task->find_attribute(calls[0].attribute));
}

TEST(LoadTask, AnUndeclaredParentTypeIsOneTypeForSemaWorldAndGround) {
  // `vessel` is never declared: sema warns and takes it as a type below object; the world
  // and the grounder see the same type, so a cup may bind a parameter of type vessel.
  std::string domain = kDomain;
  domain.replace(domain.find("(:types item manipulator - object)"), 34,
                 "(:types item - vessel manipulator - object)");
  domain.replace(domain.find("(held ?o - item)"), 16, "(held ?o - vessel)");
  diag::DiagnosticEngine diags;
  const LoadResult r = load(domain, kWorld, diags);
  ASSERT_TRUE(r.ok()) << diag::render_text(r.task->sm, diags.diagnostics());
  EXPECT_EQ(diags.warning_count(), 1u) << diag::render_text(r.task->sm, diags.diagnostics());
  const sema::DomainModel& model = *r.task->domain_model;
  const world::DomainSymbols& symbols = *r.task->symbols;
  const auto vessel = model.find_type("vessel");
  ASSERT_TRUE(vessel);
  EXPECT_TRUE(model.type(*vessel).implicit);
  EXPECT_EQ(symbols.find_type("Vessel"), vessel);
  EXPECT_EQ(symbols.type_count(), model.type_count());
  const auto item = model.find_type("item");
  EXPECT_TRUE(symbols.is_subtype(*item, *vessel));
  EXPECT_FALSE(symbols.is_subtype(*vessel, *item));
  const auto& held = r.task->task->predicates[r.task->task->predicate_index.at("held")];
  EXPECT_EQ(held.arity, 1u);
  EXPECT_EQ(symbols.find_predicate("held")->params[0], (world::TypeUnion{*vessel}));
}

TEST(LoadTask, AnUnknownTypeNameIsUnresolvedInTheModelAndItsView) {
  // The model's rule for a type name that names no type: kUnresolvedType, which fits
  // everything (sema reports it once; nothing downstream cascades).
  std::string domain = kDomain;
  domain.replace(domain.find("(held ?o - item)"), 16, "(held ?o - itme)");
  source::SourceManager sm;
  diag::DiagnosticEngine diags;
  const auto parsed = syntax::parse_file(sm, sm.add_buffer("d.pddl", domain), diags);
  ASSERT_TRUE(parsed.domain);
  const world::DomainSymbols symbols(*parsed.domain);
  const auto& param = parsed.domain->predicates[1].params[0];
  EXPECT_EQ(symbols.model().resolve(param)[0], sema::kUnresolvedType);
  EXPECT_EQ(symbols.resolve(param), (world::TypeUnion{world::kUnresolvedType}));
  EXPECT_TRUE(symbols.fits(*symbols.find_type("manipulator"), symbols.resolve(param)));
  EXPECT_EQ(symbols.spell(symbols.resolve(param)), "?");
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
