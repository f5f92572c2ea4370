// Exact applicable sets on hand-made worlds, commits, incremental re-queries, relaxed
// reachability, and the constructs grounding refuses.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <random>

#include "ground/fixture.hpp"
#include "mdesc/ground/applicability.hpp"

namespace mdesc::testing {
namespace {

using Strings = std::vector<std::string>;

Strings applicable(Fixture& f) {
  ground::Grounder g(*f.task);
  return spelled(*f.task, g.applicable());
}

ground::GroundAction action(const ground::Task& task, const std::string& text) {
  auto parsed = ground::parse_action(task, text);
  EXPECT_TRUE(parsed) << parsed.error().message;
  return parsed ? *parsed : ground::GroundAction{};
}

const char* kTyped = R"(
(define (domain typed)
  (:requirements :strips :typing)
  (:types vehicle place - object car truck - vehicle)
  (:constants depot - place)
  (:predicates (at ?v - vehicle ?p - place) (road ?a ?b - place) (marked ?x - object))
  (:action drive :parameters (?v - vehicle ?a ?b - place)
    :precondition (and (at ?v ?a) (road ?a ?b))
    :effect (and (at ?v ?b) (not (at ?v ?a))))
  (:action load :parameters (?t - truck) :precondition (at ?t depot) :effect (marked ?t))
  (:action tag :parameters (?x - (either car place)) :effect (marked ?x)))
)";

const char* kTypedProblem = R"(
(define (problem p) (:domain typed)
  (:objects c1 - car t1 t2 - truck home shop - place)
  (:init (at c1 home) (at t1 depot) (at t2 shop) (road home shop) (road shop depot)
         (road depot home)))
)";

TEST(Applicable, TypingHierarchyEitherAndConstants) {
  auto f = load(kTyped, kTypedProblem);
  ASSERT_TRUE(f->task) << f->rendered();
  EXPECT_EQ(applicable(*f),
            (Strings{"(drive c1 home shop)", "(drive t1 depot home)", "(drive t2 shop depot)",
                     "(load t1)", "(tag c1)", "(tag depot)", "(tag home)", "(tag shop)"}));
}

TEST(Applicable, NegativeAndEqualityPreconditions) {
  auto f = load(R"(
(define (domain neg)
  (:requirements :strips :negative-preconditions :equality)
  (:predicates (adj ?a ?b) (occupied ?a))
  (:action move :parameters (?a ?b)
    :precondition (and (adj ?a ?b) (not (occupied ?b)) (not (= ?a ?b)))
    :effect (occupied ?b))
  (:action swap :parameters (?a ?b)
    :precondition (and (occupied ?a) (occupied ?b) (not (= ?a ?b))) :effect (adj ?a ?b))
  (:action same :parameters (?a ?b) :precondition (and (occupied ?a) (= ?a ?b))
    :effect (adj ?a ?b)))
)",
                R"(
(define (problem p) (:domain neg) (:objects x y z)
  (:init (adj x y) (adj y z) (adj z z) (adj y x) (occupied x) (occupied z)))
)");
  ASSERT_TRUE(f->task) << f->rendered();
  EXPECT_EQ(applicable(*f),
            (Strings{"(move x y)", "(same x x)", "(same z z)", "(swap x z)", "(swap z x)"}));
}

TEST(Applicable, QuantifiersAndDisjunction) {
  auto f = load(R"(
(define (domain adl)
  (:requirements :adl)
  (:predicates (box ?b) (in ?x ?b) (red ?x) (sealed ?b))
  (:action seal :parameters (?b)
    :precondition (and (box ?b) (forall (?x) (imply (in ?x ?b) (red ?x))))
    :effect (sealed ?b))
  (:action open :parameters (?b) :precondition (and (box ?b) (exists (?x) (in ?x ?b)))
    :effect (not (sealed ?b)))
  (:action choose :parameters (?x) :precondition (or (red ?x) (box ?x)) :effect (red ?x)))
)",
                R"(
(define (problem p) (:domain adl) (:objects i1 i2 b1 b2 b3)
  (:init (box b1) (box b2) (box b3) (in i1 b1) (in i2 b2) (red i1)))
)");
  ASSERT_TRUE(f->task) << f->rendered();
  EXPECT_EQ(applicable(*f), (Strings{"(choose b1)", "(choose b2)", "(choose b3)", "(choose i1)",
                                     "(open b1)", "(open b2)", "(seal b1)", "(seal b3)"}));
}

const char* kDerived = R"(
(define (domain graph)
  (:requirements :strips :derived-predicates :negative-preconditions :existential-preconditions)
  (:predicates (node ?a) (edge ?a ?b) (path ?a ?b) (isolated ?a))
  (:derived (path ?a ?b) (edge ?a ?b))
  (:derived (path ?a ?b) (exists (?c) (and (edge ?a ?c) (path ?c ?b))))
  (:derived (isolated ?a) (and (node ?a) (not (exists (?b) (path ?a ?b)))))
  (:action go :parameters (?a ?b) :precondition (path ?a ?b) :effect (edge ?b ?a))
  (:action stuck :parameters (?a) :precondition (isolated ?a) :effect (not (node ?a))))
)";

TEST(Applicable, DerivedPredicatesStratifiedThroughNegation) {
  auto f = load(kDerived, R"(
(define (problem p) (:domain graph) (:objects n1 n2 n3 n4)
  (:init (node n1) (node n2) (node n3) (node n4) (edge n1 n2) (edge n2 n3)))
)");
  ASSERT_TRUE(f->task) << f->rendered();
  ground::Grounder g(*f->task);
  EXPECT_EQ(spelled(*f->task, g.applicable()),
            (Strings{"(go n1 n2)", "(go n1 n3)", "(go n2 n3)", "(stuck n3)", "(stuck n4)"}));
  // Adding edge n3 -> n2 closes a cycle: n3 is no longer isolated, paths n2->n2 etc. appear.
  g.apply(action(*f->task, "go n2 n3"));
  EXPECT_EQ(spelled(*f->task, g.applicable()),
            (Strings{"(go n1 n2)", "(go n1 n3)", "(go n2 n2)", "(go n2 n3)", "(go n3 n2)",
                     "(go n3 n3)", "(stuck n4)"}));
  EXPECT_EQ(spelled(*f->task, g.applicable()), spelled(*f->task, g.applicable_from_scratch()));
}

TEST(Applicable, UnstratifiableDerivedIsAnError) {
  auto f = load(R"(
(define (domain bad)
  (:requirements :strips :derived-predicates :negative-preconditions)
  (:predicates (p ?a) (q ?a))
  (:derived (p ?a) (not (q ?a)))
  (:derived (q ?a) (p ?a))
  (:action a :parameters (?x) :precondition (p ?x) :effect (and)))
)",
                "(define (problem p) (:domain bad) (:objects o) (:init))");
  EXPECT_FALSE(f->task);
  ASSERT_FALSE(f->diags.diagnostics().empty());
  EXPECT_EQ(f->diags.diagnostics().back().id, diag::DiagId::UnstratifiedDerived);
}

const char* kGateDomain = R"(
(define (domain gate)
  (:requirements :strips :typing :motion-descriptors)
  (:types cup manipulator)
  (:predicates (free ?m - manipulator))
  (:attributes (top ?c - cup) - point)
  (:action reach :parameters (?c - cup ?m - manipulator)
    :precondition (and (free ?m) (reachable ?c top))
    :effect (not (free ?m))))
)";

std::string gate_world(bool with_model) {
  std::string w = R"J({"domain": "gate", "objects": [
    {"name": "near", "type": "cup", "attributes": {"top": {"point": [0.5, 0.0, 0.3]}}},
    {"name": "far", "type": "cup", "attributes": {"top": {"point": [2.0, 0.0, 0.3]}}},
    {"name": "arm", "type": "manipulator"}],
    "init": ["(free arm)"])J";
  if (with_model)
    w += R"J(, "reachability": {"sphere": {"center": [0, 0, 0.3], "min_radius": 0.1,
                                          "max_radius": 0.9}})J";
  return w + "}";
}

TEST(Applicable, ReachabilityGate) {
  auto f = load(kGateDomain, gate_world(true));
  ASSERT_TRUE(f->task) << f->rendered();
  ground::Grounder g(*f->task);
  EXPECT_EQ(spelled(*f->task, g.applicable()), (Strings{"(reach near arm)"}));
  // The far cup is carried within reach: only the gated schema is recomputed.
  const auto before = g.stats().schemas_recomputed;
  g.set_attribute(*f->task->find_object("far"), *f->task->find_attribute("top"),
                  descriptor::PointAttr{Eigen::Vector3d(0.0, 0.6, 0.3)});
  EXPECT_EQ(spelled(*f->task, g.applicable()), (Strings{"(reach far arm)", "(reach near arm)"}));
  EXPECT_EQ(g.stats().schemas_recomputed, before + 1);
  // Inside min_radius is out of reach too.
  g.set_attribute(*f->task->find_object("far"), *f->task->find_attribute("top"),
                  descriptor::PointAttr{Eigen::Vector3d(0.0, 0.05, 0.3)});
  EXPECT_EQ(spelled(*f->task, g.applicable()), (Strings{"(reach near arm)"}));
  // Relaxed reachability uses the same gate.
  EXPECT_EQ(spelled(*f->task, g.reachable()), (Strings{"(reach near arm)"}));
}

TEST(Applicable, NoReachabilityModelMeansEverythingInReach) {
  auto f = load(kGateDomain, gate_world(false));
  ASSERT_TRUE(f->task) << f->rendered();
  EXPECT_EQ(applicable(*f), (Strings{"(reach far arm)", "(reach near arm)"}));
}

TEST(Apply, ConditionalForallAndAddWinsOverDelete) {
  auto f = load(R"(
(define (domain paint)
  (:requirements :adl)
  (:predicates (block ?x) (color ?c) (painted ?x ?c) (wet ?x) (dry ?x))
  (:action paint :parameters (?c) :precondition (color ?c)
    :effect (and (forall (?x) (when (block ?x) (painted ?x ?c)))
                 (forall (?x) (when (wet ?x) (and (not (wet ?x)) (dry ?x))))))
  (:action toggle :parameters (?x) :precondition (block ?x)
    :effect (and (not (block ?x)) (block ?x) (not (dry ?x)))))
)",
                R"(
(define (problem p) (:domain paint) (:objects a b red)
  (:init (block a) (block b) (color red) (wet b) (dry a)))
)");
  ASSERT_TRUE(f->task) << f->rendered();
  ground::Grounder g(*f->task);
  const ground::StateChange c = g.apply(action(*f->task, "paint red"));
  std::vector<std::string> added, deleted;
  for (const auto& a : c.added) added.push_back(f->task->spell(a.pred, a.args));
  for (const auto& a : c.deleted) deleted.push_back(f->task->spell(a.pred, a.args));
  std::sort(added.begin(), added.end());
  EXPECT_EQ(added, (Strings{"(dry b)", "(painted a red)", "(painted b red)"}));
  EXPECT_EQ(deleted, (Strings{"(wet b)"}));
  const ground::StateChange t = g.apply(action(*f->task, "toggle a"));
  EXPECT_TRUE(t.added.empty());  // (block a) deleted and added: stays true, no change
  ASSERT_EQ(t.deleted.size(), 1u);
  EXPECT_EQ(f->task->spell(t.deleted[0].pred, t.deleted[0].args), "(dry a)");
  const auto block = f->task->predicate_index.at("block");
  EXPECT_TRUE(g.holds(block, std::vector<ground::ObjectId>{*f->task->find_object("a")}));
}

TEST(Apply, OnlySchemasReadingAChangedPredicateAreRecomputed) {
  auto f = load(kTyped, kTypedProblem);
  ASSERT_TRUE(f->task) << f->rendered();
  ground::Grounder g(*f->task);
  g.applicable();
  const auto before = g.stats().schemas_recomputed;
  EXPECT_EQ(before, 3u);
  g.apply(action(*f->task, "tag home"));  // changes `marked`, which no precondition reads
  g.applicable();
  EXPECT_EQ(g.stats().schemas_recomputed, before);
  g.apply(action(*f->task, "drive t1 depot home"));  // changes `at`: drive and load
  EXPECT_EQ(spelled(*f->task, g.applicable()),
            (Strings{"(drive c1 home shop)", "(drive t1 home shop)", "(drive t2 shop depot)",
                     "(tag c1)", "(tag depot)", "(tag home)", "(tag shop)"}));
  EXPECT_EQ(g.stats().schemas_recomputed, before + 2);
}

// A logistics-like world with derived predicates and negative preconditions, big enough for
// random walks to visit many states.
const char* kWalkDomain = R"(
(define (domain walk)
  (:requirements :adl :derived-predicates)
  (:types place thing - object truck package - thing)
  (:predicates (at ?t - thing ?p - place) (in ?p - package ?t - truck) (road ?a ?b - place)
               (busy ?t - truck) (served ?p - place) (full ?t - truck))
  (:derived (served ?p - place) (exists (?k - package) (at ?k ?p)))
  (:derived (full ?t - truck) (exists (?k - package) (in ?k ?t)))
  (:action drive :parameters (?t - truck ?a ?b - place)
    :precondition (and (at ?t ?a) (road ?a ?b) (not (= ?a ?b)))
    :effect (and (at ?t ?b) (not (at ?t ?a))))
  (:action load :parameters (?k - package ?t - truck ?p - place)
    :precondition (and (at ?k ?p) (at ?t ?p) (not (busy ?t)))
    :effect (and (in ?k ?t) (not (at ?k ?p)) (busy ?t)))
  (:action unload :parameters (?k - package ?t - truck ?p - place)
    :precondition (and (in ?k ?t) (at ?t ?p) (or (served ?p) (not (full ?t)) (busy ?t)))
    :effect (and (at ?k ?p) (not (in ?k ?t)) (not (busy ?t))))
  (:action rest :parameters (?t - truck)
    :precondition (forall (?p - place) (imply (at ?t ?p) (not (served ?p))))
    :effect (not (busy ?t))))
)";

std::string walk_problem() {
  std::string objects = "p0 p1 p2 p3 p4 p5 - place t0 t1 t2 - truck k0 k1 k2 k3 k4 - package";
  std::string init;
  for (int i = 0; i < 6; ++i)
    for (int j : {i + 1, i + 2})
      init += " (road p" + std::to_string(i) + " p" + std::to_string(j % 6) + ")";
  for (int t = 0; t < 3; ++t)
    init += " (at t" + std::to_string(t) + " p" + std::to_string(2 * t) + ")";
  for (int k = 0; k < 5; ++k) init += " (at k" + std::to_string(k) + " p" + std::to_string(k) + ")";
  return "(define (problem w) (:domain walk) (:objects " + objects + ") (:init" + init + "))";
}

TEST(Incremental, EqualsFromScratchAfterRandomCommits) {
  auto f = load(kWalkDomain, walk_problem());
  ASSERT_TRUE(f->task) << f->rendered();
  ground::Grounder g(*f->task);
  ground::Grounder fresh(*f->task);
  std::mt19937 rng(20240611);
  std::size_t steps = 0;
  for (; steps < 300; ++steps) {
    const ground::GroundActionList& now = g.applicable();
    ASSERT_EQ(spelled(*f->task, now), spelled(*f->task, g.applicable_from_scratch()))
        << "after " << steps << " commits";
    fresh.reset(g.facts());
    ASSERT_EQ(spelled(*f->task, now), spelled(*f->task, fresh.applicable()))
        << "after " << steps << " commits";
    ASSERT_FALSE(now.empty());
    const ground::GroundAction a =
        now.value(std::uniform_int_distribution<std::size_t>(0, now.size() - 1)(rng));
    ASSERT_TRUE(g.is_applicable(a));
    g.apply(a);
  }
  // The cache did real work savings: fewer joins than schemas x queries.
  EXPECT_LT(g.stats().schemas_recomputed, g.stats().queries * f->task->schemas.size());
}

TEST(Reachable, RelaxedFixpointFromTheState) {
  auto f = load(kTyped, kTypedProblem);
  ASSERT_TRUE(f->task) << f->rendered();
  ground::Grounder g(*f->task);
  // Every vehicle can reach every place around the ring; load needs a truck at the depot.
  Strings expected;
  for (const char* v : {"c1", "t1", "t2"})
    for (const char* ab : {"depot home", "home shop", "shop depot"})
      expected.push_back(std::string("(drive ") + v + " " + ab + ")");
  for (const char* s :
       {"(load t1)", "(load t2)", "(tag c1)", "(tag depot)", "(tag home)", "(tag shop)"})
    expected.push_back(s);
  EXPECT_EQ(spelled(*f->task, g.reachable()), expected);
  EXPECT_EQ(spelled(*f->task, ground::reachable_actions(*f->task)), expected);
}

TEST(Reachable, StaticNegationChecksActionsButNotTheFixpoint) {
  // Fast Downward's semantics: (not (depot ?b)) drops (put a d) from the result, but the
  // Datalog program ignores negative conditions, so (top d) is reached and (lift d) with it.
  auto f = load(R"(
(define (domain fd)
  (:requirements :strips :negative-preconditions)
  (:predicates (depot ?b) (top ?b) (loc ?b))
  (:action put :parameters (?a ?b) :precondition (and (top ?a) (loc ?b) (not (depot ?b)))
    :effect (top ?b))
  (:action lift :parameters (?b) :precondition (and (top ?b) (depot ?b)) :effect (not (top ?b))))
)",
                "(define (problem p) (:domain fd) (:objects a d) (:init (top a) (loc a) (loc d) "
                "(depot d)))");
  ASSERT_TRUE(f->task) << f->rendered();
  EXPECT_EQ(spelled(*f->task, ground::reachable_actions(*f->task)),
            (Strings{"(lift d)", "(put a a)", "(put d a)"}));
}

TEST(Reachable, ActionsWithoutAnyPossibleEffectAreDropped) {
  auto f = load(R"(
(define (domain noop)
  (:requirements :strips)
  (:predicates (p ?x) (q ?x))
  (:action nothing :parameters (?x) :precondition (p ?x) :effect (and))
  (:action unq :parameters (?x) :precondition (p ?x) :effect (not (q ?x))))
)",
                "(define (problem p) (:domain noop) (:objects a b) (:init (p a) (p b) (q b)))");
  ASSERT_TRUE(f->task) << f->rendered();
  // (unq a) deletes (q a), which is never reachable: no effect, as in Fast Downward.
  EXPECT_EQ(spelled(*f->task, ground::reachable_actions(*f->task)), (Strings{"(unq b)"}));
}

TEST(Unsupported, NumericFluentsAndDurativeActionsNameTheConstruct) {
  auto numeric = load(R"(
(define (domain fuel)
  (:requirements :strips :numeric-fluents)
  (:predicates (at ?x))
  (:functions (fuel))
  (:action go :parameters (?x) :precondition (> (fuel) 0)
    :effect (and (at ?x) (decrease (fuel) 1))))
)",
                      "(define (problem p) (:domain fuel) (:objects a) (:init (= (fuel) 3)))");
  EXPECT_FALSE(numeric->task);
  bool found = false;
  for (const auto& d : numeric->diags.diagnostics())
    found = found || (d.id == diag::DiagId::UnsupportedConstruct &&
                      d.message.find("numeric fluents") != std::string::npos && d.range.valid());
  EXPECT_TRUE(found) << numeric->rendered();

  auto durative = load(R"(
(define (domain timed)
  (:requirements :strips :durative-actions)
  (:predicates (at ?x))
  (:durative-action go :parameters (?x) :duration (= ?duration 1)
    :condition (at start (at ?x)) :effect (at end (not (at ?x)))))
)",
                       "(define (problem p) (:domain timed) (:objects a) (:init (at a)))");
  EXPECT_FALSE(durative->task);
  found = false;
  for (const auto& d : durative->diags.diagnostics())
    found = found || (d.id == diag::DiagId::UnsupportedConstruct &&
                      d.message.find("durative") != std::string::npos);
  EXPECT_TRUE(found) << durative->rendered();
}

// Conditions that lint accepts but grounding cannot evaluate: a PDDL3 preference (also
// under a quantifier) and a timed condition in an instantaneous action. Each is named where
// it is written, and no task is made.
TEST(Unsupported, PreferencesAndTimedConditionsInAnActionAreRefused) {
  const auto refused = [](const std::string& precondition, const char* requirement) {
    auto f = load(fmt::format(R"(
(define (domain d)
  (:requirements :adl {})
  (:predicates (p ?x) (q ?x))
  (:action a :parameters (?x) :precondition {} :effect (q ?x)))
)",
                              requirement, precondition),
                  "(define (problem w) (:domain d) (:objects o) (:init (p o)))");
    EXPECT_FALSE(f->task);
    std::vector<std::string> out;
    for (const auto& d : f->diags.diagnostics()) {
      EXPECT_EQ(d.id, diag::DiagId::UnsupportedConstruct);
      const auto at = f->sm.line_col(d.range.start());
      out.push_back(fmt::format("{}:{} {}", at.line, at.column, d.message));
    }
    return out;
  };
  EXPECT_EQ(refused("(and (p ?x) (preference good (q ?x)))", ":preferences"),
            (Strings{"5:57 preferences (PDDL3) cannot be grounded; mdesc ground evaluates hard "
                     "conditions only"}));
  EXPECT_EQ(refused("(forall (?y) (preference (p ?y)))", ":preferences"),
            (Strings{"5:58 preferences (PDDL3) cannot be grounded; mdesc ground evaluates hard "
                     "conditions only"}));
  EXPECT_EQ(refused("(at start (p ?x))", ":durative-actions"),
            (Strings{"5:45 durative actions: (at start ...) is a timed condition; mdesc ground "
                     "grounds instantaneous actions only"}));
}

TEST(Unsupported, ActionCostsAreIgnoredWithARemark) {
  auto f =
      load(R"(
(define (domain cost)
  (:requirements :strips :action-costs)
  (:predicates (p ?x))
  (:functions (total-cost) - number)
  (:action a :parameters (?x) :precondition (p ?x) :effect (and (not (p ?x)) (increase (total-cost) 2))))
)",
           "(define (problem q) (:domain cost) (:objects o) (:init (p o) (= (total-cost) 0)))");
  ASSERT_TRUE(f->task) << f->rendered();
  EXPECT_EQ(applicable(*f), (Strings{"(a o)"}));
  ASSERT_EQ(f->task->remarks.size(), 1u);
  EXPECT_NE(f->task->remarks[0].find("action costs"), std::string::npos);
}

TEST(Unsupported, DomainCannotNameProblemObjects) {
  auto f = load(R"(
(define (domain tyre)
  (:requirements :strips)
  (:predicates (have ?x))
  (:action use :parameters () :precondition (have wrench) :effect (not (have wrench))))
)",
                "(define (problem p) (:domain tyre) (:objects wrench) (:init (have wrench)))");
  EXPECT_FALSE(f->task);
  ASSERT_FALSE(f->diags.diagnostics().empty());
  EXPECT_NE(f->diags.diagnostics()[0].message.find("'wrench' is not a constant"),
            std::string::npos);
}

TEST(ParseAction, AcceptsBothFormsAndSuggests) {
  auto f = load(kTyped, kTypedProblem);
  ASSERT_TRUE(f->task) << f->rendered();
  const auto a = ground::parse_action(*f->task, "(drive c1 home shop)");
  const auto b = ground::parse_action(*f->task, "DRIVE c1 Home shop");
  ASSERT_TRUE(a && b);
  EXPECT_EQ(*a, *b);
  EXPECT_EQ(ground::spell(*f->task, *a), "(drive c1 home shop)");
  auto failure = [&](std::string_view text) {
    const auto parsed = ground::parse_action(*f->task, text);
    EXPECT_FALSE(parsed) << text;
    if (parsed) return std::string();
    EXPECT_EQ(parsed.error().id, diag::DiagId::BadOptionValue) << text;
    return parsed.error().message;
  };
  EXPECT_EQ(failure("drvie c1 home shop"), "unknown action 'drvie'; did you mean 'drive'?");
  EXPECT_EQ(failure("drive c1 home"), "'drive' takes 3 arguments, got 2");
  EXPECT_EQ(failure("load t3"), "unknown object 't3'; did you mean 't1'?");
  EXPECT_EQ(failure(" ( ) "), "empty action; write it as \"pick sponge1 table1 jaco\"");
}

}  // namespace
}  // namespace mdesc::testing

namespace mdesc::testing {
namespace {

// Four ways an action can stand in a world: applicable now; applicable only after another
// action's effect (relaxed reachability finds it); applicable but without effects (kept here,
// unlike reachable()); and never (its precondition needs an atom nothing adds).
const char* kLife = R"(
(define (domain life)
  (:requirements :strips :typing)
  (:types cup)
  (:predicates (full ?c - cup) (empty ?c - cup) (cracked ?c - cup))
  (:action fill :parameters (?c - cup) :precondition (empty ?c) :effect (full ?c))
  (:action drink :parameters (?c - cup) :precondition (full ?c) :effect (empty ?c))
  (:action look :parameters (?c - cup) :precondition (empty ?c))
  (:action glue :parameters (?c - cup) :precondition (cracked ?c) :effect (not (cracked ?c))))
)";
const char* kLifeProblem =
    "(define (problem p) (:domain life) (:objects c - cup) (:init (empty c)))";

TEST(NeverApplicable, OnlyWhatNoGroundingCanEverApply) {
  auto f = load(kLife, kLifeProblem);
  ASSERT_TRUE(f->task) << f->rendered();
  const auto never = ground::never_applicable_schemas(*f->task, 0);
  ASSERT_EQ(never.size(), 1u);
  EXPECT_EQ(f->task->schemas[never[0]].name, "glue");
  // reachable() keeps only actions with an effect: look is missing there, not dead.
  EXPECT_EQ(spelled(*f->task, ground::reachable_actions(*f->task)),
            (Strings{"(drink c)", "(fill c)"}));
}

TEST(NeverApplicable, LintReportsEachAtItsNameAndNothingForAWorldWithoutObjects) {
  auto f = load(kLife, kLifeProblem, false);
  ASSERT_TRUE(f->world) << f->rendered();
  diag::DiagnosticEngine engine;
  EXPECT_EQ(ground::check_applicability(*f->domain.domain, *f->world, engine), 1u);
  ASSERT_EQ(engine.diagnostics().size(), 1u);
  const diag::Diagnostic& d = engine.diagnostics()[0];
  EXPECT_EQ(d.id, diag::DiagId::ActionNeverApplicable);
  EXPECT_EQ(d.severity, diag::Severity::kWarning);
  EXPECT_EQ(f->sm.text(d.range), "glue");
  EXPECT_NE(d.message.find("'glue'"), std::string::npos);

  // With no cup at all, every action is dead.
  auto g = load(kLife, "(define (problem p) (:domain life) (:init))", false);
  ASSERT_TRUE(g->world) << g->rendered();
  diag::DiagnosticEngine all;
  EXPECT_EQ(ground::check_applicability(*g->domain.domain, *g->world, all), 4u);
}

TEST(NeverApplicable, AWorldPastTheBudgetIsNotJudged) {
  auto f = load(kLife, kLifeProblem, false);
  ASSERT_TRUE(f->world) << f->rendered();
  diag::DiagnosticEngine engine;
  EXPECT_EQ(ground::check_applicability(*f->domain.domain, *f->world, engine, 1), 0u);
  EXPECT_TRUE(engine.diagnostics().empty());
}

}  // namespace
}  // namespace mdesc::testing
