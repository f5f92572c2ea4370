#include "mdesc/recognize/engine.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>

#include "ground/fixture.hpp"
#include "mdesc/ground/limits.hpp"
#include "mdesc/recognize/explain.hpp"
#include "mdesc/syntax/parser.hpp"
#include "mdesc/world/world.hpp"
#include "recognize/kitchen.hpp"
#include "support/paths.hpp"

namespace mdesc::recognize {
namespace {

std::vector<std::string> names(const Engine& e) {
  std::vector<std::string> out;
  for (std::size_t k = 0; k < e.feasible().size(); ++k) out.push_back(e.name(k));
  return out;
}

TEST(Engine, FeasibleSetIsTheApplicableSetSorted) {
  Kitchen k;
  Engine e = k.engine();
  EXPECT_EQ(names(e), (std::vector<std::string>{"pick bottle1 table1 jaco", "pick cup1 table1 jaco",
                                                "pick sponge1 table1 jaco"}));
  for (const auto& s : e.scores()) EXPECT_NEAR(s.p, 1.0 / 3, 1e-12);
}

TEST(Engine, DownwardMotionAboveTheSpongeRecognizesPickingIt) {
  Kitchen k;
  Engine e = k.engine();
  // Straight down over the sponge: perpendicular to its (horizontal) axis and toward it, but
  // parallel to the standing cup's and bottle's axes.
  Eigen::Vector3d p(0.55, 0.25, 0.25);
  for (int i = 0; i < 30; ++i) {
    e.step(moving(i * 0.01, p, {0, 0, -0.1}));
    p.z() -= 0.001;
  }
  ASSERT_TRUE(e.intention());
  EXPECT_EQ(e.name(*e.intention()), "pick sponge1 table1 jaco");
  EXPECT_GT(e.scores()[*e.intention()].p, 0.9);
}

TEST(Engine, HorizontalApproachRecognizesTheCupNotTheSponge) {
  Kitchen k;
  Engine e = k.engine();
  Eigen::Vector3d p(0.25, -0.05, 0.06);
  for (int i = 0; i < 30; ++i) {
    e.step(moving(i * 0.01, p, {0.1, 0, 0}));
    p.x() += 0.001;
  }
  ASSERT_TRUE(e.intention());
  EXPECT_EQ(e.name(*e.intention()), "pick cup1 table1 jaco");
}

TEST(Engine, CommitAppliesEffectsAndRestartsTheBelief) {
  Kitchen k;
  Engine e = k.engine();
  e.step(moving(0, {0.55, 0.25, 0.25}, {0, 0, -0.1}));
  auto pick = e.parse_action("(pick sponge1 table1 jaco)");
  ASSERT_TRUE(pick) << pick.error().message;
  auto r = e.commit(*pick);
  EXPECT_EQ(r.feasible_after, 2u);
  EXPECT_EQ(names(e),
            (std::vector<std::string>{"place sponge1 table1 jaco", "wipe sponge1 table1 jaco"}));
  for (const auto& s : e.scores()) EXPECT_NEAR(s.p, 0.5, 1e-12);
}

TEST(Engine, GraspWhileUncertainCommitsNothing) {
  Kitchen k;
  Engine e = k.engine();
  EXPECT_FALSE(e.intention());  // uniform over three: 1/3 < 0.5
  EXPECT_FALSE(e.commit_event(trace::EventKind::kGrasp).has_value());
  EXPECT_EQ(e.feasible().size(), 3u);
}

TEST(Engine, OneFeasibleActionIsRecognizedWithoutMotion) {
  Kitchen k;
  Engine e = k.engine();
  e.commit(*e.parse_action("pick sponge1 table1 jaco"));
  e.commit(*e.parse_action("wipe sponge1 table1 jaco"));  // table clean now
  ASSERT_EQ(e.feasible().size(), 1u);
  e.step(moving(1, {0.5, 0.2, 0.2}, {0, 0, 0}));  // idle
  ASSERT_TRUE(e.intention());
  EXPECT_EQ(e.name(*e.intention()), "place sponge1 table1 jaco");
}

TEST(Engine, ReachableGateExcludesPouringWhenTheCupMovesAway) {
  Kitchen k;
  Engine e = k.engine();
  e.commit(*e.parse_action("pick bottle1 table1 jaco"));
  auto has_pour = [&] {
    for (const auto& n : names(e))
      if (n.rfind("pour", 0) == 0) return true;
    return false;
  };
  EXPECT_TRUE(has_pour());
  // The cup is carried out of reach (perception update): pour is no longer feasible.
  auto moved = e.update_attribute("cup1", "top", descriptor::PointAttr{{2.0, 0, 0.1}});
  EXPECT_TRUE(moved) << moved.error().message;
  EXPECT_FALSE(has_pour());
  const auto unknown = e.update_attribute("cup9", "top", descriptor::PointAttr{{0, 0, 0}});
  ASSERT_FALSE(unknown);
  EXPECT_EQ(unknown.error().id, diag::DiagId::WorldUnknownObject);
  EXPECT_EQ(unknown.error().message, "unknown object \"cup9\"");
  const auto no_attribute = e.update_attribute("cup1", "rim", descriptor::PointAttr{{0, 0, 0}});
  ASSERT_FALSE(no_attribute);
  EXPECT_EQ(no_attribute.error().id, diag::DiagId::WorldUnknownAttribute);
  EXPECT_EQ(no_attribute.error().message, "cup1 has no attribute \"rim\"");
  const auto kind = e.update_attribute("cup1", "top", descriptor::LineAttr{{0, 0, 0}, {0, 0, 1}});
  ASSERT_FALSE(kind);
  EXPECT_EQ(kind.error().id, diag::DiagId::WorldAttributeKind);
  EXPECT_EQ(kind.error().message, "cup1.top is a point, not a line");
}

TEST(GroundedActions, AreTheFeasibleOrReachableSetAndStopAtTheLimit) {
  Kitchen k;
  const auto feasible = grounded_actions(*k.task, &*k.model, false);
  ASSERT_TRUE(feasible) << feasible.error().message;
  EXPECT_EQ(feasible->size(), k.engine().feasible().size());
  const auto reachable = grounded_actions(*k.task, nullptr, true);
  ASSERT_TRUE(reachable) << reachable.error().message;
  EXPECT_GE(reachable->size(), feasible->size());
  const auto picks = grounded_actions(*k.task, &*k.model, false, "pick");
  ASSERT_TRUE(picks) << picks.error().message;
  ASSERT_GT(picks->size(), 0u);
  for (auto a : *picks) EXPECT_EQ(k.task->schemas[a.schema].name, "pick");
  const auto unknown = grounded_actions(*k.task, &*k.model, false, "pik");
  ASSERT_FALSE(unknown);
  EXPECT_EQ(unknown.error().id, diag::DiagId::BadOptionValue);
  EXPECT_EQ(unknown.error().message, "the domain has no action 'pik'; did you mean 'pick'?");
  ground::set_max_work(1);
  const auto limited = grounded_actions(*k.task, &*k.model, false);
  const auto limited_reachable = grounded_actions(*k.task, nullptr, true);
  ground::set_max_work(0);
  ASSERT_FALSE(limited);
  EXPECT_EQ(limited.error().id, diag::DiagId::GroundingLimit);
  EXPECT_NE(limited.error().message.find("takes more than 1 steps (--max-actions)"),
            std::string::npos)
      << limited.error().message;
  ASSERT_FALSE(limited_reachable);
  EXPECT_EQ(limited_reachable.error().id, diag::DiagId::GroundingLimit);
}

TEST(Engine, AGapIsReportedNotAReset) {
  for (auto kind : kAllRecognizers) {
    Kitchen k;
    Engine e = k.engine(kind);
    for (int i = 0; i < 20; ++i) e.step(moving(i * 0.01, {0.55, 0.25, 0.25}, {0, 0, -0.1}));
    ASSERT_TRUE(e.intention()) << recognizer_name(kind);
    const std::vector<ActionScore> before(e.scores().begin(), e.scores().end());
    Sample late = moving(5.0, {0.55, 0.25, 0.25}, {0, 0, 0});  // 4.8 s later, idle
    late.dt.reset();
    e.step(late);
    EXPECT_TRUE(e.after_gap());
    for (std::size_t a = 0; a < before.size(); ++a)
      EXPECT_EQ(e.scores()[a].p, before[a].p) << recognizer_name(kind);
  }
}

TEST(Engine, IdleSamplesLeaveEveryBeliefUnchanged) {
  for (auto kind : kAllRecognizers) {
    Kitchen k;
    Engine e = k.engine(kind);
    Eigen::Vector3d p(0.55, 0.25, 0.25);
    for (int i = 0; i < 15; ++i) {
      e.step(moving(i * 0.01, p, {0.02, 0, -0.1}));
      p.z() -= 0.001;
    }
    const std::vector<ActionScore> before(e.scores().begin(), e.scores().end());
    const auto intention = e.intention();
    // Ten seconds of a resting hand (below eps_v and eps_w), sampled at 100 Hz.
    for (int i = 0; i < 1000; ++i) {
      Sample rest = moving(0.15 + i * 0.01, p, {0.001, 0, 0});
      rest.w_WE = {0, 0.005, 0};
      e.step(rest);
      EXPECT_FALSE(e.sample_had_evidence());
    }
    for (std::size_t a = 0; a < before.size(); ++a)
      EXPECT_EQ(e.scores()[a].p, before[a].p) << recognizer_name(kind) << " action " << a;
    EXPECT_EQ(e.intention(), intention) << recognizer_name(kind);
  }
}

TEST(Engine, NoEvidenceYetIsUncertainNotTheFirstAction) {
  for (auto kind : kAllRecognizers) {
    Kitchen k;
    Engine e = k.engine(kind);
    e.step(moving(0, {0.3, 0, 0.4}, {0, 0, 0}));  // idle: a tie at 1/3 each
    EXPECT_FALSE(e.intention()) << recognizer_name(kind);
    EXPECT_FALSE(e.evidence_backed());
  }
}

TEST(Engine, AGraspAfterAStillHandCommitsWhatWasBeingDone) {
  for (auto kind : kAllRecognizers) {
    Kitchen k;
    Engine e = k.engine(kind);
    Eigen::Vector3d p(0.55, 0.25, 0.25);
    for (int i = 0; i < 30; ++i) {
      e.step(moving(i * 0.01, p, {0, 0, -0.1}));
      p.z() -= 0.001;
    }
    // The hand stops above the sponge, then the gripper closes.
    for (int i = 0; i < 50; ++i) e.step(moving(0.3 + i * 0.01, p, {0, 0, 0}));
    auto c = e.commit_event(trace::EventKind::kGrasp);
    ASSERT_TRUE(c) << recognizer_name(kind);
    EXPECT_EQ(e.name(c->action), "pick sponge1 table1 jaco") << recognizer_name(kind);
    // A second grasp right after (a double click) commits nothing: one event, one action.
    EXPECT_FALSE(e.commit_event(trace::EventKind::kGrasp)) << recognizer_name(kind);
    EXPECT_EQ(e.feasible().size(), 2u);
  }
}

TEST(Engine, AnEventCommitsOnlyAnActionItCanEnd) {
  Kitchen k;
  Engine e = k.engine();
  e.commit(*e.parse_action("pick sponge1 table1 jaco"));
  // Wiping: moving within the table's plane. A release does not end a wipe (its effects free
  // nothing), and no place was recognized: unresolved.
  Eigen::Vector3d p(0.5, 0.2, 0.05);
  for (int i = 0; i < 60; ++i) {
    e.step(moving(i * 0.01, p, {0.1, 0, 0}));
    p.x() += 0.001;
  }
  ASSERT_TRUE(e.intention());
  ASSERT_EQ(e.name(*e.intention()), "wipe sponge1 table1 jaco");
  EXPECT_FALSE(e.commit_event(trace::EventKind::kGrasp));
  EXPECT_FALSE(e.commit_event(trace::EventKind::kRelease));
  const auto wipe = e.feasible_index(*e.parse_action("wipe sponge1 table1 jaco"));
  const auto place = e.feasible_index(*e.parse_action("place sponge1 table1 jaco"));
  ASSERT_TRUE(wipe && place);
  EXPECT_FALSE(e.event_ends(*wipe, trace::EventKind::kRelease));
  EXPECT_TRUE(e.event_ends(*place, trace::EventKind::kRelease));
  EXPECT_FALSE(e.event_ends(*place, trace::EventKind::kGrasp));
}

TEST(Engine, MaxentPrefersTheGoalTheCommandHeadsFor) {
  Kitchen k;
  Engine e = k.engine(RecognizerKind::kMaxent);
  Eigen::Vector3d p(0.3, 0.0, 0.4);
  const Eigen::Vector3d bottle(0.6, -0.2, 0.2);
  for (int i = 0; i < 100; ++i) {
    Eigen::Vector3d v = (bottle - p).normalized() * 0.1;
    e.step(moving(i * 0.01, p, v));
    p += v * 0.01;
  }
  ASSERT_TRUE(e.top());
  EXPECT_EQ(e.name(*e.top()), "pick bottle1 table1 jaco");
}

TEST(Explain, PreconditionsAreListedWithTheirValues) {
  Kitchen k;
  Engine e = k.engine();
  e.commit(*e.parse_action("pick sponge1 table1 jaco"));
  auto a = e.parse_action("pick cup1 table1 jaco");
  auto conds = explain_precondition(*k.task, e.grounder(), *a);
  ASSERT_EQ(conds.size(), 2u);
  EXPECT_EQ(conds[0].text, "(free jaco)");
  EXPECT_FALSE(conds[0].value);
  EXPECT_EQ(conds[1].text, "(on cup1 table1)");
  EXPECT_TRUE(conds[1].value);
  // The line of pick's precondition, found in the file: the header comment may grow.
  const std::string text = slurp(testing::source_dir() / "domains/kitchen.pddl");
  const auto at = text.find(":precondition (and (free ?m) (on ?o ?s))");
  ASSERT_NE(at, std::string::npos);
  const auto line =
      1 + std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n');
  EXPECT_EQ(static_cast<std::ptrdiff_t>(k.sm.line_col(conds[0].range.start()).line), line);
}

TEST(Explain, MotionCallsCarryCostsAndGeometry) {
  Kitchen k;
  Engine e = k.engine();
  auto a = e.parse_action("pick sponge1 table1 jaco");
  Sample s = moving(0, {0.55, 0.25, 0.25}, {0, 0, -0.1});
  auto calls = explain_motion(e, *a, s);
  ASSERT_EQ(calls.size(), 2u);
  EXPECT_EQ(calls[0].id, descriptor::DescriptorId::kPerpendicularTo);
  ASSERT_TRUE(calls[0].eval.cost);
  EXPECT_NEAR(*calls[0].eval.cost, 0.0, 1e-9);  // straight down, axis horizontal
  ASSERT_TRUE(calls[1].eval.target_W);
  EXPECT_NEAR(calls[1].eval.distance_m, 0.23, 1e-9);
  EXPECT_NEAR(*combined_cost(e, calls, s), 0.0, 1e-9);
}

// Every kind of condition `mdesc explain` can list: equality, negation, disjunction, both
// quantifiers (bound variables keep their names), an implication, a reachability gate and an
// empty `()` (true; lint accepts it in a conjunction).
const char* kPackDomain = R"(
(define (domain pack)
  (:requirements :adl :motion-descriptors)
  (:types box item manipulator)
  (:predicates (in ?x - item ?b - box) (red ?x - item) (open ?b - box) (free ?m - manipulator))
  (:attributes (top ?b - box) - point)
  (:action pack :parameters (?b ?c - box ?m - manipulator)
    :precondition (and (not (= ?b ?c)) (or (open ?b) (free ?m)) (exists (?x - item) (in ?x ?b))
                       (forall (?x - item) (imply (in ?x ?b) (red ?x))) (reachable ?b top) ())
    :effect (and (not (free ?m)) ())))
)";

std::string pack_world(bool with_model) {
  std::string w = R"J({"domain": "pack", "objects": [
    {"name": "b1", "type": "box", "attributes": {"top": {"point": [0.5, 0.0, 0.3]}}},
    {"name": "b2", "type": "box", "attributes": {"top": {"point": [2.0, 0.0, 0.3]}}},
    {"name": "i1", "type": "item"}, {"name": "i2", "type": "item"},
    {"name": "arm", "type": "manipulator"}],
    "init": ["(in i1 b1)", "(red i1)", "(in i2 b2)", "(free arm)"])J";
  if (with_model)
    w += R"J(, "reachability": {"sphere": {"center": [0, 0, 0.3], "min_radius": 0.1,
                                          "max_radius": 0.9}})J";
  return w + "}";
}

struct Explained {
  std::vector<std::string> text;
  std::vector<bool> value;
};

Explained explained(testing::Fixture& f, const std::string& action) {
  ground::Grounder g(*f.task);
  const auto a = ground::parse_action(*f.task, action);
  EXPECT_TRUE(a) << a.error().message;
  Explained out;
  if (!a) return out;
  for (const auto& c : explain_precondition(*f.task, g, *a)) {
    out.text.push_back(c.text);
    out.value.push_back(c.value);
  }
  return out;
}

// pack's conjuncts as explain spells them for the boxes b and c (the arm is always "arm").
std::vector<std::string> pack_conjuncts(const std::string& b, const std::string& c) {
  return {"(not (= " + b + " " + c + "))",   "(or (open " + b + ") (free arm))",
          "(exists (?x) (in ?x " + b + "))", "(forall (?x) (or (not (in ?x " + b + ")) (red ?x)))",
          "(reachable " + b + " top)",       "(and)"};
}

TEST(Explain, CompoundConditionsAreSpelledAndEvaluated) {
  struct Case {
    bool model;  // the world has a reachability sphere
    const char *b, *c;
    std::vector<bool> values;
  };
  const Case cases[] = {
      {true, "b1", "b2", {true, true, true, true, true, true}},
      // b2 = b2, b2 holds an item that is not red, and it lies outside the sphere.
      {true, "b2", "b2", {false, true, true, false, false, true}},
      // Without a reachability model every gate is open.
      {false, "b2", "b1", {true, true, true, false, true, true}},
  };
  for (const Case& k : cases) {
    auto f = testing::load(kPackDomain, pack_world(k.model));
    ASSERT_TRUE(f->task) << f->rendered();
    const auto got = explained(*f, std::string("pack ") + k.b + " " + k.c + " arm");
    EXPECT_EQ(got.text, pack_conjuncts(k.b, k.c));
    EXPECT_EQ(got.value, k.values) << k.b << ' ' << k.c << (k.model ? "" : " without a model");
  }
}

}  // namespace
}  // namespace mdesc::recognize
