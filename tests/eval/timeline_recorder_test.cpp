// The --plot timeline of score and eval (mdesc/eval/timeline_recorder.hpp), recorded from a
// replay of a short kitchen trace: one probability per sample for every series, the labelled
// segment closed where the label ends, and the commits.

#include "mdesc/eval/timeline_recorder.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "recognize/kitchen.hpp"
#include "support/files.hpp"

namespace mdesc::eval {
namespace {

namespace fs = std::filesystem;

/// A listener that only lets the replay run to its end.
class Nothing final : public recognize::TraceListener {};

constexpr const char* kTrace =
    R"({"mdesc_trace":1,"period":0.01}
{"t":0.00,"position":[0.3,0.0,0.4],"linear":[0.1,0.1,-0.1],"label":"pick  sponge1 table1 jaco"}
{"t":0.01,"position":[0.301,0.001,0.399],"linear":[0.1,0.1,-0.1]}
{"t":0.02,"position":[0.302,0.002,0.398],"linear":[0.1,0.1,-0.1],"label":null}
{"t":0.03,"position":[0.303,0.003,0.397],"linear":[0.1,0.1,-0.1]}
{"t":0.03,"commit":"pick sponge1 table1 jaco"}
)";

TEST(EvalTimelineRecorder, RecordsEverySampleTheLabelledSegmentAndTheCommit) {
  const fs::path dir = fs::temp_directory_path() / ("mdesc-timeline-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path trace = dir / "run.trace.ndjson";
  ASSERT_TRUE(testing::write_text(trace, kTrace));

  recognize::Kitchen kitchen;
  recognize::Engine engine = kitchen.engine();
  Nothing inner;
  Timeline tl;
  TimelineListener listener(inner, tl);
  const recognize::ReplayOutcome out =
      recognize::replay_trace(engine, trace.string(), {}, listener);
  fs::remove_all(dir);
  ASSERT_FALSE(out.error) << out.error->to_string();

  ASSERT_EQ(tl.t.size(), 4u);
  EXPECT_DOUBLE_EQ(tl.t.back(), 0.03);
  ASSERT_FALSE(tl.series.empty());
  for (const Timeline::Series& s : tl.series) {
    EXPECT_EQ(s.p.size(), tl.t.size()) << s.action;
    for (double p : s.p) EXPECT_TRUE(p >= 0.0 && p <= 1.0) << s.action;
  }
  // Named as the engine spells the action (the trace's double space is gone), from the label
  // to the last sample before it ended.
  ASSERT_EQ(tl.segments.size(), 1u);
  EXPECT_EQ(tl.segments[0].label, "pick sponge1 table1 jaco");
  EXPECT_DOUBLE_EQ(tl.segments[0].start, 0.0);
  EXPECT_DOUBLE_EQ(tl.segments[0].end, 0.01);
  ASSERT_EQ(tl.commits.size(), 1u);
  EXPECT_DOUBLE_EQ(tl.commits[0].t, 0.03);
  EXPECT_EQ(tl.commits[0].action, "pick sponge1 table1 jaco");
}

TEST(EvalTimelineRecorder, AnEventThatCommittedNothingIsACommitWithoutAnAction) {
  Timeline tl;
  TimelineRecorder rec(tl);
  rec.commit(1.5, std::nullopt);
  rec.finish();
  ASSERT_EQ(tl.commits.size(), 1u);
  EXPECT_DOUBLE_EQ(tl.commits[0].t, 1.5);
  EXPECT_EQ(tl.commits[0].action, "");
  EXPECT_TRUE(tl.segments.empty());
}

}  // namespace
}  // namespace mdesc::eval
