// eval::add_actions, header_world_name and trace_text: `mdesc simulate`'s spec from text, and
// the trace it writes.
#include "mdesc/eval/simulate_spec.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "recognize/kitchen.hpp"

namespace mdesc::eval {
namespace {

using recognize::Kitchen;

TEST(EvalSimulateSpec, ActionsTakeTheirStylesInOrder) {
  Kitchen k;
  SimulationSpec spec;
  EXPECT_TRUE(
      add_actions(spec, *k.task, {"pick cup1 table1 jaco", "place cup1 table1 jaco"}, {"above"}));
  ASSERT_EQ(spec.actions.size(), 2u);
  EXPECT_EQ(spec.actions[0].style, ApproachStyle::kAbove);
  EXPECT_EQ(spec.actions[1].style, ApproachStyle::kAuto);
}

TEST(EvalSimulateSpec, AnActionThatDoesNotParseIsNamed) {
  Kitchen k;
  SimulationSpec spec;
  const diag::Status added = add_actions(spec, *k.task, {"pick nothing table1 jaco"}, {});
  ASSERT_FALSE(added);
  EXPECT_EQ(added.error().id, diag::DiagId::BadOptionValue);
  EXPECT_EQ(added.error().message.rfind("--action 'pick nothing table1 jaco': ", 0), 0u)
      << added.error().message;
}

TEST(EvalSimulateSpec, ASpecThatCannotBeSimulatedFailsNamingTheAction) {
  Kitchen k;
  SimulationSpec spec;
  const auto none = simulate(*k.task, *k.model, *k.loaded->world, spec);
  ASSERT_FALSE(none);
  EXPECT_EQ(none.error().id, diag::DiagId::BadOptionValue);
  EXPECT_EQ(none.error().message, "no actions to simulate");
  ASSERT_TRUE(add_actions(spec, *k.task, {"place cup1 table1 jaco"}, {}));
  const auto early = simulate(*k.task, *k.model, *k.loaded->world, spec);
  ASSERT_FALSE(early);
  EXPECT_EQ(early.error().id, diag::DiagId::BadOptionValue);
  EXPECT_EQ(early.error().message,
            "action 1 'place cup1 table1 jaco' is not applicable in the initial state");
  spec.op.autonomy = 2;
  const auto invalid = simulate(*k.task, *k.model, *k.loaded->world, spec);
  ASSERT_FALSE(invalid);
  EXPECT_EQ(invalid.error().message, "autonomy must be in [0, 1]");
}

TEST(EvalSimulateSpec, TheHeaderNamesTheWorldRelativeToTheTrace) {
  namespace fs = std::filesystem;
  const std::string world = (fs::current_path() / "w" / "kitchen.world.json").string();
  EXPECT_EQ(header_world_name(world, (fs::current_path() / "out" / "t.ndjson").string()),
            "../w/kitchen.world.json");
  EXPECT_EQ(header_world_name("w/kitchen.world.json", "-"), "w/kitchen.world.json");
  EXPECT_EQ(header_world_name("w/kitchen.world.json", ""), "w/kitchen.world.json");
  EXPECT_EQ(header_world_name("kitchen.world.json", "t.ndjson"), "kitchen.world.json");
}

TEST(EvalSimulateSpec, TheTraceIsItsHeaderThenALinePerRecord) {
  Kitchen k;
  SimulationSpec spec;
  ASSERT_TRUE(add_actions(spec, *k.task, {"pick sponge1 table1 jaco"}, {}));
  spec.world_name = "kitchen.world.json";
  const auto simulated = simulate(*k.task, *k.model, *k.loaded->world, spec);
  ASSERT_TRUE(simulated) << simulated.error().message;
  const Simulation& sim = *simulated;
  const std::string text = trace_text(sim);
  EXPECT_EQ(static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')),
            sim.records.size() + 1);
  EXPECT_EQ(text.rfind("{\"mdesc_trace\":1", 0), 0u) << text.substr(0, 80);
  EXPECT_NE(text.find("\"world\":\"kitchen.world.json\""), std::string::npos);
}

}  // namespace
}  // namespace mdesc::eval
