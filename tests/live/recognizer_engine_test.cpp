// live::RecognizerEngine, the recognizer of `score` on the loop, and the frames it assumes.
#include "mdesc/live/recognizer_engine.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <vector>

#include "mdesc/live/frames.hpp"
#include "mdesc/live/record.hpp"
#include "recognize/kitchen.hpp"

namespace mdesc::live {
namespace {

using recognize::Kitchen;

/// A cycle at time t with the hand at p commanded at v (m/s).
CycleInput cycle(double t, const Eigen::Vector3d& p, const Eigen::Vector3d& v) {
  CycleInput in;
  in.t = t;
  in.pose.p_BE = p;
  in.velocity.v_B = v;
  return in;
}

/// Thirty cycles straight down over the sponge (the recognizer's test of picking it).
Intention move_down_to_the_sponge(RecognizerEngine& adapter) {
  Eigen::Vector3d p(0.55, 0.25, 0.25);
  Intention last;
  for (int i = 0; i < 30; ++i) {
    last = adapter.step(cycle(i * 0.01, p, {0, 0, -0.1}));
    p.z() -= 0.001;
  }
  return last;
}

TEST(LiveRecognizerEngine, EachCycleIsASampleAndTheIntentionFollows) {
  Kitchen k;
  recognize::Engine engine = k.engine();
  RecognizerEngine adapter(engine, 0.01);
  EXPECT_EQ(adapter.feasible(), 3u);
  const Intention first = adapter.step(cycle(0, {0.55, 0.25, 0.25}, {0, 0, -0.1}));
  EXPECT_FALSE(first.action);   // one sample is not enough evidence
  EXPECT_GT(first.p, 1.0 / 3);  // the best one's p, short of the threshold
  EXPECT_FALSE(first.commit);
  const Intention i = move_down_to_the_sponge(adapter);
  ASSERT_TRUE(i.action);
  EXPECT_EQ(*i.action, "pick sponge1 table1 jaco");
  EXPECT_GT(i.p, 0.9);
  EXPECT_FALSE(i.commit);
  EXPECT_TRUE(adapter.outcomes().empty());
  EXPECT_TRUE(adapter.commits().empty());
  EXPECT_TRUE(adapter.errors().empty());
}

TEST(LiveRecognizerEngine, AGraspCommitsWhatTheOperatorWasDoing) {
  Kitchen k;
  recognize::Engine engine = k.engine();
  RecognizerEngine adapter(engine, 0.01);
  move_down_to_the_sponge(adapter);
  const std::array<OperatorEvent, 1> grasp{OperatorEvent::kGrasp};
  CycleInput in = cycle(0.3, {0.55, 0.25, 0.22}, {0, 0, 0});
  in.events = grasp;
  const Intention i = adapter.step(in);
  // The intention is the one after the sample, before the commit.
  ASSERT_TRUE(i.action);
  EXPECT_EQ(*i.action, "pick sponge1 table1 jaco");
  ASSERT_TRUE(i.commit);
  EXPECT_EQ(*i.commit, "pick sponge1 table1 jaco");
  ASSERT_EQ(adapter.outcomes().size(), 1u);
  EXPECT_EQ(adapter.outcomes()[0].event, OperatorEvent::kGrasp);
  EXPECT_EQ(adapter.outcomes()[0].commit, i.commit);
  EXPECT_EQ(adapter.outcomes()[0].feasible_after, 2u);  // place or wipe the sponge
  EXPECT_EQ(adapter.feasible(), 2u);

  // A cycle the loop did not step (no pose) has no outcomes, whatever the last step had.
  CycleRecord no_pose;
  no_pose.pose_valid = false;
  EXPECT_TRUE(adapter.outcomes(no_pose).empty());
  CycleRecord stepped;
  stepped.pose_valid = true;
  EXPECT_EQ(adapter.outcomes(stepped).size(), 1u);

  // The next cycle starts afresh.
  const Intention next = adapter.step(cycle(0.31, {0.55, 0.25, 0.22}, {0, 0, 0}));
  EXPECT_FALSE(next.commit);
  EXPECT_TRUE(adapter.outcomes().empty());
}

TEST(LiveRecognizerEngine, AGraspWhileUncertainCommitsNothing) {
  Kitchen k;
  recognize::Engine engine = k.engine();
  RecognizerEngine adapter(engine, 0.01);
  const std::array<OperatorEvent, 1> grasp{OperatorEvent::kGrasp};
  CycleInput in = cycle(0, {0.3, 0.0, 0.4}, {0, 0, 0});
  in.events = grasp;
  const Intention i = adapter.step(in);
  EXPECT_FALSE(i.commit);
  ASSERT_EQ(adapter.outcomes().size(), 1u);
  EXPECT_FALSE(adapter.outcomes()[0].commit);
  EXPECT_EQ(adapter.outcomes()[0].feasible_after, 3u);
}

TEST(LiveRecognizerEngine, ExplicitCommitsApplyAfterTheEventsAndBadOnesAreReported) {
  Kitchen k;
  recognize::Engine engine = k.engine();
  RecognizerEngine adapter(engine, 0.01);
  const std::vector<std::string> commits{"pick cup1 table1 jaco", "pick sponge1 table1 jaco"};
  CycleInput in = cycle(1.25, {0.3, 0.0, 0.4}, {0, 0, 0});
  in.commits = commits;
  const Intention i = adapter.step(in);
  EXPECT_FALSE(i.commit);  // explicit commits are the trace's, not the engine's
  ASSERT_EQ(adapter.commits().size(), 1u);
  EXPECT_EQ(adapter.commits()[0].first, "pick cup1 table1 jaco");
  EXPECT_EQ(adapter.commits()[0].second, adapter.feasible());
  // The hand holds the cup: picking the sponge is not applicable.
  ASSERT_EQ(adapter.errors().size(), 1u);
  EXPECT_TRUE(
      adapter.errors()[0].starts_with("t = 1.250 s: commit: 'pick sponge1 table1 jaco' "
                                      "is not applicable now"))
      << adapter.errors()[0];
}

TEST(LiveRecognizerEngine, AnObjectUpdateOfAnUnknownObjectIsReported) {
  Kitchen k;
  recognize::Engine engine = k.engine();
  RecognizerEngine adapter(engine, 0.01);
  trace::ObjectUpdate u;
  u.object = "teapot9";
  u.attribute = "top";
  const std::vector<trace::ObjectUpdate> updates{u};
  CycleInput in = cycle(0.5, {0.3, 0.0, 0.4}, {0, 0, 0});
  in.objects = updates;
  adapter.step(in);
  ASSERT_EQ(adapter.errors().size(), 1u);
  EXPECT_TRUE(adapter.errors()[0].starts_with("t = 0.500 s: ")) << adapter.errors()[0];
}

TEST(LiveFrames, TheWorldFrameIsTheBaseFrame) {
  world::Manipulator m;
  m.p_WE = {0.3, -0.1, 0.4};
  m.q_WE = Eigen::Quaterniond(Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()));
  const Pose p = base_pose(m);
  EXPECT_EQ(p.p_BE, m.p_WE);
  EXPECT_TRUE(p.q_BE.isApprox(m.q_WE, 0.0));

  CycleInput in = cycle(2.5, {0.1, 0.2, 0.3}, {0.01, 0.02, 0.03});
  in.velocity.w_B = {0.1, 0, -0.1};
  in.pose.q_BE = m.q_WE;
  const trace::TraceRecord r = sample_record(in);
  EXPECT_EQ(r.t, 2.5);
  EXPECT_TRUE(r.has_sample);
  EXPECT_EQ(r.position_W, in.pose.p_BE);
  EXPECT_EQ(r.linear_W, in.velocity.v_B);
  ASSERT_TRUE(r.angular_W);
  EXPECT_EQ(*r.angular_W, in.velocity.w_B);
  ASSERT_TRUE(r.orientation_W);
  EXPECT_TRUE(r.orientation_W->isApprox(in.pose.q_BE, 0.0));
  EXPECT_TRUE(r.objects.empty());
  EXPECT_FALSE(r.event);
  EXPECT_FALSE(r.commit);
}

TEST(LiveRecognizerRecorder, AnEventsCommitIsNotWrittenTwice) {
  const auto path = std::filesystem::temp_directory_path() /
                    ("mdesc-recognizer-recorder-" + std::to_string(::getpid()) + ".ndjson");
  const auto opened = open_recording(path.string());
  ASSERT_TRUE(opened) << opened.error().message;
  std::FILE* f = *opened;
  {
    RecognizerRecorder rec(f, TraceHeader{0.01, {}}, path.string());
    const std::array<OperatorEvent, 1> grasp{OperatorEvent::kGrasp};
    CycleRecord c;
    c.pose_valid = true;
    c.input = cycle(0.5, {0.3, 0, 0.4}, {0, 0, 0});
    c.input.events = grasp;
    c.intention.commit = "pick sponge1 table1 jaco";
    EXPECT_TRUE(rec.on_cycle(c));
    CycleRecord alone = c;
    alone.input.t = 0.51;
    alone.input.events = {};
    EXPECT_TRUE(rec.on_cycle(alone));  // a commit without an event is written
  }
  std::fclose(f);
  std::ifstream in(path);
  const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  std::filesystem::remove(path);
  std::vector<nlohmann::json> events, commits;
  std::size_t start = 0;
  for (std::size_t nl; (nl = text.find('\n', start)) != std::string::npos; start = nl + 1) {
    const auto j = nlohmann::json::parse(text.substr(start, nl - start));
    if (j.contains("event")) events.push_back(j);
    if (j.contains("commit")) commits.push_back(j);
  }
  ASSERT_EQ(events.size(), 1u) << text;
  EXPECT_EQ(events[0]["t"], 0.5);
  ASSERT_EQ(commits.size(), 1u) << text;  // the grasp line commits it when scored
  EXPECT_EQ(commits[0]["t"], 0.51);
  EXPECT_EQ(commits[0]["commit"], "pick sponge1 table1 jaco");
}

TEST(LiveRecording, SameFileAsFindsTheInputARecordingWouldDestroy) {
  const auto dir = std::filesystem::temp_directory_path();
  const auto a = dir / ("mdesc-same-file-a-" + std::to_string(::getpid()));
  const auto link = dir / ("mdesc-same-file-l-" + std::to_string(::getpid()));
  std::ofstream(a) << "x";
  std::filesystem::create_symlink(a, link);
  EXPECT_EQ(same_file_as(link.string(), {"", "-", a.string()}), a.string());
  EXPECT_FALSE(same_file_as(link.string(), {"", "-", "/nonexistent"}));
  EXPECT_FALSE(same_file_as((dir / "mdesc-no-such-file").string(), {a.string()}));
  std::filesystem::remove(link);
  std::filesystem::remove(a);
  const auto unwritable = open_recording("/nonexistent-dir/x.ndjson");
  ASSERT_FALSE(unwritable);
  EXPECT_EQ(unwritable.error().id, diag::DiagId::FileUnavailable);
  EXPECT_EQ(unwritable.error().message,
            "cannot write '/nonexistent-dir/x.ndjson': No such file or directory");
}

}  // namespace
}  // namespace mdesc::live
