// recognize::moment_from_trace and moment_from_command, the moment `mdesc explain` explains.
#include "mdesc/recognize/moment.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "recognize/kitchen.hpp"

namespace mdesc::recognize {
namespace {

const std::string kTrace =
    (testing::source_dir() / "examples/kitchen/pick-sponge.trace.ndjson").string();

TEST(RecognizeMoment, ACommandStartsAtTheManipulator) {
  Kitchen k;
  Engine engine = k.engine();
  Sample s;
  ASSERT_TRUE(moment_from_command(engine, *k.loaded->world,
                                  {std::nullopt, Eigen::Vector3d(0, 0, -0.1), std::nullopt}, s));
  EXPECT_EQ(s.p_WE, Eigen::Vector3d(0.3, 0.0, 0.4));
  EXPECT_EQ(s.v_WE, Eigen::Vector3d(0, 0, -0.1));
  EXPECT_EQ(s.dt, 0.01);
  const Command at{Eigen::Vector3d(0.5, 0.2, 0.1), std::nullopt, std::nullopt};
  ASSERT_TRUE(moment_from_command(engine, *k.loaded->world, at, s));
  EXPECT_EQ(s.p_WE, Eigen::Vector3d(0.5, 0.2, 0.1));
}

TEST(RecognizeMoment, ACommandThatIsNotFiniteIsRefused) {
  Kitchen k;
  Engine engine = k.engine();
  Sample s;
  const Command c{std::nullopt, Eigen::Vector3d(NAN, 0, 0), std::nullopt};
  EXPECT_FALSE(moment_from_command(engine, *k.loaded->world, c, s));
}

TEST(RecognizeMoment, ATraceStopsAtTheFirstSampleAtOrAfterTheTime) {
  diag::DiagnosticEngine diags;
  auto loaded = load_task({(testing::source_dir() / "domains/kitchen.pddl").string(),
                           (testing::source_dir() / "examples/kitchen/kitchen.world.json").string(),
                           "",
                           {},
                           {}},
                          diags);
  ASSERT_TRUE(loaded.ok());
  Engine engine(*loaded.task->task, *loaded.task->model, {});
  const TraceMoment m = moment_from_trace(engine, kTrace, 0.015, {});
  ASSERT_TRUE(m.sample) << m.sample.error().message;
  EXPECT_NEAR(m.sample->t, 0.02, 1e-9);
  EXPECT_FALSE(m.replay_error);

  Engine again(*loaded.task->task, *loaded.task->model, {});
  const TraceMoment late = moment_from_trace(again, kTrace, 100, {});
  ASSERT_FALSE(late.sample);
  EXPECT_FALSE(late.replay_error);
  EXPECT_EQ(late.sample.error().id, diag::DiagId::BadOptionValue);
  EXPECT_EQ(late.sample.error().message, "'" + kTrace + "' has no sample at or after t = 100 s");
}

TEST(RecognizeMoment, ATraceThatCannotBeReadIsAReplayError) {
  Kitchen k;
  Engine engine = k.engine();
  const TraceMoment m = moment_from_trace(engine, "/nonexistent.trace.ndjson", 1, {});
  ASSERT_FALSE(m.sample);
  ASSERT_TRUE(m.replay_error);
  EXPECT_EQ(m.sample.error().id, m.replay_error->id);
  EXPECT_EQ(m.sample.error().message, m.replay_error->message);
  EXPECT_EQ(m.replay_error->line, 0u);  // not about a line: the message names the trace
  EXPECT_NE(m.replay_error->to_string().find("/nonexistent.trace.ndjson"), std::string::npos)
      << m.replay_error->to_string();
}

}  // namespace
}  // namespace mdesc::recognize
