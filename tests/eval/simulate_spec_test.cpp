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
  EXPECT_EQ(
      add_actions(spec, *k.task, {"pick cup1 table1 jaco", "place cup1 table1 jaco"}, {"above"}),
      "");
  ASSERT_EQ(spec.actions.size(), 2u);
  EXPECT_EQ(spec.actions[0].style, ApproachStyle::kAbove);
  EXPECT_EQ(spec.actions[1].style, ApproachStyle::kAuto);
}

TEST(EvalSimulateSpec, AnActionThatDoesNotParseIsNamed) {
  Kitchen k;
  SimulationSpec spec;
  const std::string e = add_actions(spec, *k.task, {"pick nothing table1 jaco"}, {});
  EXPECT_EQ(e.rfind("--action 'pick nothing table1 jaco': ", 0), 0u) << e;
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
  ASSERT_EQ(add_actions(spec, *k.task, {"pick sponge1 table1 jaco"}, {}), "");
  spec.world_name = "kitchen.world.json";
  const Simulation sim = simulate(*k.task, *k.model, *k.loaded->world, spec);
  ASSERT_EQ(sim.error, "");
  const std::string text = trace_text(sim);
  EXPECT_EQ(static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')),
            sim.records.size() + 1);
  EXPECT_EQ(text.rfind("{\"mdesc_trace\":1", 0), 0u) << text.substr(0, 80);
  EXPECT_NE(text.find("\"world\":\"kitchen.world.json\""), std::string::npos);
}

}  // namespace
}  // namespace mdesc::eval
