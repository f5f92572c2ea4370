// recognize::explain: the Explanation value of `mdesc explain`, and its renderings.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "mdesc/recognize/explain.hpp"
#include "recognize/kitchen.hpp"

namespace mdesc::recognize {
namespace {

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(Explanation, AFeasibleActionIsRankedWithItsCallsAndCost) {
  Kitchen k;
  Engine e = k.engine();
  const Sample s = moving(0, {0.55, 0.25, 0.25}, {0, 0, -0.1});  // straight down to the sponge
  e.step(s);
  const auto r = explain(e, k.sm, s, "(pick sponge1 table1 jaco)");
  ASSERT_TRUE(r) << r.error().message;
  const Explanation& x = *r;
  EXPECT_EQ(x.action, "pick sponge1 table1 jaco");
  EXPECT_EQ(x.recognizer, kDefaultRecognizer);
  EXPECT_EQ(x.sample.p_WE, s.p_WE);
  ASSERT_EQ(x.conditions.size(), 2u);
  EXPECT_EQ(x.conditions[0].text, "(free jaco)");
  EXPECT_TRUE(x.conditions[0].value);
  EXPECT_EQ(x.conditions[0].at.file, "kitchen.pddl");
  EXPECT_GT(x.conditions[0].at.line, 0u);
  EXPECT_EQ(x.failing, 0u);
  EXPECT_TRUE(x.applicable);
  EXPECT_TRUE(x.feasible);
  EXPECT_EQ(x.feasibility, Feasibility::kHolds);
  ASSERT_EQ(x.calls.size(), 2u);
  EXPECT_EQ(x.calls[0].id, descriptor::DescriptorId::kPerpendicularTo);
  ASSERT_TRUE(x.total_cost);
  EXPECT_NEAR(*x.total_cost, 0.0, 1e-9);
  EXPECT_EQ(x.feasible_count, 3u);
  EXPECT_EQ(x.rank, 1u);
  EXPECT_GT(x.p, 1.0 / 3);
  ASSERT_TRUE(x.top);
  EXPECT_EQ(x.top->action, x.action);
  EXPECT_DOUBLE_EQ(x.top->p, x.p);

  const std::string text = render_explanation_text(x);
  EXPECT_TRUE(text.starts_with("(pick sponge1 table1 jaco) at t = 0.000 s, fused recognizer\n"));
  EXPECT_TRUE(contains(text, "Feasible: yes, all 2 preconditions hold.\n"));
  EXPECT_TRUE(contains(text, "  total C = 0.000 "));
  EXPECT_TRUE(contains(text, "Rank: 1 of 3 feasible actions, p = "));
  EXPECT_FALSE(contains(text, "The top is"));  // it is the top
  EXPECT_EQ(text.back(), '\n');
}

TEST(Explanation, AnInfeasibleActionSaysWhichConditionFails) {
  Kitchen k;
  Engine e = k.engine();
  e.commit(*e.parse_action("pick sponge1 table1 jaco"));
  const Sample s = moving(0, {0.3, 0.0, 0.4}, {0.1, 0, 0});
  e.step(s);
  const auto r = explain(e, k.sm, s, "pick cup1 table1 jaco");
  ASSERT_TRUE(r) << r.error().message;
  const Explanation& x = *r;
  EXPECT_FALSE(x.applicable);
  EXPECT_FALSE(x.feasible);
  EXPECT_EQ(x.feasibility, Feasibility::kFails);
  EXPECT_EQ(x.failing, 1u);
  EXPECT_FALSE(x.conditions[0].value);  // (free jaco): the sponge is held
  EXPECT_FALSE(x.rank);
  EXPECT_EQ(x.p, 0.0);
  EXPECT_EQ(x.feasible_count, 2u);  // place and wipe the sponge
  ASSERT_TRUE(x.top);
  EXPECT_NE(x.top->action, x.action);

  const std::string text = render_explanation_text(x);
  EXPECT_TRUE(contains(text, "Feasible: no, 1 of 2 preconditions is false.\n"));
  EXPECT_TRUE(contains(text, "  FALSE  (free jaco)"));
  EXPECT_TRUE(contains(text, "   <- fails\n"));
  EXPECT_TRUE(contains(text, "Rank: not ranked; it is not among the 2 feasible actions."));
  EXPECT_TRUE(contains(text, " The top is ("));
  EXPECT_TRUE(text.ends_with(x.intention ? " Intention: (" + *x.intention + ").\n"
                                         : std::string(" Intention: uncertain.\n")));
}

TEST(Explanation, JsonCarriesTheValue) {
  Kitchen k;
  Engine e = k.engine();
  const Sample s = moving(0, {0.55, 0.25, 0.25}, {0, 0, -0.1});
  e.step(s);
  const auto r = explain(e, k.sm, s, "pick sponge1 table1 jaco");
  ASSERT_TRUE(r) << r.error().message;
  const std::string text = render_explanation_json(*r);
  ASSERT_EQ(text.back(), '\n');
  const auto j = nlohmann::json::parse(text);
  EXPECT_EQ(j["action"], "pick sponge1 table1 jaco");
  EXPECT_EQ(j["recognizer"], "fused");
  EXPECT_EQ(j["feasible"], true);
  EXPECT_EQ(j["rank"], 1);
  EXPECT_EQ(j["feasible_count"], 3);
  ASSERT_EQ(j["preconditions"].size(), 2u);
  EXPECT_EQ(j["preconditions"][1]["condition"], "(on sponge1 table1)");
  EXPECT_EQ(j["preconditions"][1]["file"], "kitchen.pddl");
  ASSERT_EQ(j["descriptors"].size(), 2u);
  EXPECT_EQ(j["descriptors"][0]["descriptor"], "perpendicular-to");
  EXPECT_EQ(j["descriptors"][0]["explanation"], describe_call(r->calls[0]));
  EXPECT_EQ(j["command"]["linear"], nlohmann::json({0.0, 0.0, -0.1}));
  EXPECT_TRUE(j["intention"].is_null());
}

TEST(Explanation, AnActionThatDoesNotParseIsAnError) {
  Kitchen k;
  Engine e = k.engine();
  const auto r = explain(e, k.sm, moving(0, {0.3, 0, 0.4}, {0, 0, 0}), "fly sponge1");
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().id, diag::DiagId::BadOptionValue);
  EXPECT_EQ(r.error().message, "unknown action 'fly'");
}

}  // namespace
}  // namespace mdesc::recognize
