// `mdesc live` end to end, the real binary: the kitchen domain and world, a replayed trace
// through the sim arm, the recording read back by `mdesc score`, SIGINT, and input errors.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "live_cli_support.hpp"

namespace mdesc::live {
namespace {

using namespace std::chrono_literals;
using testing::Child;
using testing::exit_code;
using testing::json_lines;
using testing::kDomain;
using testing::kPick;
using testing::kWorld;
using testing::short_trace;
using testing::spawn_mdesc;
using testing::TempDir;

TEST(LiveCli, ReplaysATraceThroughTheSimArmAndTheRecordingScoresTheSame) {
  TempDir dir;
  const auto trace = short_trace(dir, 100);
  const auto rec = dir.path / "rec.trace.ndjson";
  Child live = spawn_mdesc(dir, {"live", kDomain, kWorld, "--input", "replay:" + trace.string(),
                                 "--format", "ndjson", "--record", rec.string()});
  ASSERT_EQ(exit_code(live, 30s), 0) << testing::slurp(dir.path / "err");
  const std::string err = testing::slurp(dir.path / "err");
  EXPECT_NE(err.find("work p50"), std::string::npos) << err;
  EXPECT_NE(err.find("jitter p50"), std::string::npos) << err;

  // One line per cycle at 100 Hz, on nominal times: deadlines a loaded machine skipped leave
  // holes, never extra or early lines.
  const auto out = json_lines(dir.path / "out");
  ASSERT_GE(out.size(), 60u) << err;
  std::size_t named = 0, pick = 0;
  long long prev_k = -1;
  bool committed = false;
  for (const auto& j : out) {
    ASSERT_TRUE(j.is_object());
    const double t = j["t"].get<double>();
    const long long k = std::llround(t * 100);
    EXPECT_NEAR(t, static_cast<double>(k) / 100, 1e-12);
    EXPECT_GT(k, prev_k);
    prev_k = k;
    ASSERT_TRUE(j.contains("linear") && j.contains("angular") && j.contains("faults") &&
                j.contains("p"));
    if (!j["intention"].is_null()) ++named;
    if (j["intention"] == kPick) ++pick;
    if (j.contains("events")) {
      EXPECT_EQ(j["events"][0]["event"], "grasp");
      committed = committed || j["events"][0].value("commit", "") == kPick;
    }
  }
  // The replay spans 1 s, plus the stop cycles.
  EXPECT_LE(prev_k, 100 + 3 + 30);
  EXPECT_GE(prev_k, 99);
  EXPECT_GT(named, 10u);
  EXPECT_GT(pick, 10u) << "the sim arm moving toward the sponge is recognized as picking it";
  EXPECT_TRUE(committed) << "the grasp commits the pick";

  // score reads the recording unchanged and finds the same intention in every sample.
  Child score = spawn_mdesc(
      dir, {"score", kDomain, kWorld, rec.string(), "--format", "ndjson", "--top", "1"});
  ASSERT_EQ(exit_code(score, 30s), 0) << testing::slurp(dir.path / "err");
  std::vector<nlohmann::json> scored, live_samples;
  for (auto& j : json_lines(dir.path / "out")) {
    if (j.contains("ranking")) scored.push_back(std::move(j));
  }
  for (const auto& j : out) {
    const auto& f = j["faults"];
    if (std::find(f.begin(), f.end(), "arm-waiting") != f.end()) continue;  // nothing recorded
    live_samples.push_back(j);
  }
  std::size_t rec_samples = 0;
  for (const auto& j : json_lines(rec)) rec_samples += j.contains("position") ? 1 : 0;
  EXPECT_EQ(scored.size(), rec_samples);
  ASSERT_EQ(scored.size(), live_samples.size());
  for (std::size_t i = 0; i < scored.size(); ++i) {
    EXPECT_EQ(scored[i]["t"], live_samples[i]["t"]);
    EXPECT_EQ(scored[i]["intention"], live_samples[i]["intention"]) << "t = " << scored[i]["t"];
    // score prints p to 6 significant digits.
    EXPECT_NEAR(scored[i]["p"].get<double>(), live_samples[i]["p"].get<double>(), 1e-6);
  }
}

TEST(LiveCli, ReplayAppliesCommitAndObjectsLinesAsScoreDoes) {
  // A replay with an objects line (the cup moves out of the way) and a commit line: live must
  // apply both, record both, and score must read the recording to the same intentions.
  TempDir dir;
  const auto base = short_trace(dir, 80);
  auto lines = testing::read_lines(base);
  lines.pop_back();  // the grasp: the explicit commit below does its work
  const auto trace = dir.path / "commit.trace.ndjson";
  {
    std::ofstream out(trace);
    for (std::size_t i = 0; i < lines.size(); ++i) {
      out << lines[i] << '\n';
      if (i == 10)
        out << R"({"t": 0.095, "objects": {"cup1": {"top": {"point": [0.45, -0.1, 0.12]}}}})"
            << '\n';
      if (i == 60) out << R"({"t": 0.595, "commit": "pick sponge1 table1 jaco"})" << '\n';
    }
  }
  const auto rec = dir.path / "rec.trace.ndjson";
  Child live = spawn_mdesc(dir, {"live", kDomain, kWorld, "--input", "replay:" + trace.string(),
                                 "--format", "ndjson", "--record", rec.string()});
  ASSERT_EQ(exit_code(live, 30s), 0) << testing::slurp(dir.path / "err");
  const auto out = json_lines(dir.path / "out");
  bool committed = false;
  for (const auto& j : out)
    if (j.contains("commits"))
      committed =
          committed || (j["commits"][0]["commit"] == kPick && j["commits"][0]["feasible"] == 2);
  EXPECT_TRUE(committed) << "the replayed commit line is applied";
  std::size_t rec_commits = 0, rec_objects = 0;
  for (const auto& j : json_lines(rec)) {
    rec_commits += j.contains("commit") ? 1 : 0;
    rec_objects += j.contains("objects") ? 1 : 0;
  }
  EXPECT_EQ(rec_commits, 1u);
  EXPECT_EQ(rec_objects, 1u);
  Child score = spawn_mdesc(
      dir, {"score", kDomain, kWorld, rec.string(), "--format", "ndjson", "--top", "1"});
  ASSERT_EQ(exit_code(score, 30s), 0) << testing::slurp(dir.path / "err");
  std::vector<nlohmann::json> scored, live_samples;
  for (auto& j : json_lines(dir.path / "out"))
    if (j.contains("ranking")) scored.push_back(std::move(j));
  for (const auto& j : out) {
    const auto& f = j["faults"];
    if (std::find(f.begin(), f.end(), "arm-waiting") == f.end()) live_samples.push_back(j);
  }
  ASSERT_EQ(scored.size(), live_samples.size());
  for (std::size_t i = 0; i < scored.size(); ++i) {
    EXPECT_EQ(scored[i]["t"], live_samples[i]["t"]);
    EXPECT_EQ(scored[i]["intention"], live_samples[i]["intention"]) << "t = " << scored[i]["t"];
    EXPECT_NEAR(scored[i]["p"].get<double>(), live_samples[i]["p"].get<double>(), 1e-6);
  }
}

TEST(LiveCli, SigintStopsTheArmAndExits130) {
  TempDir dir;
  testing::Pipe commands;
  const auto rec = dir.path / "rec.trace.ndjson";
  Child live = spawn_mdesc(dir,
                           {"live", kDomain, kWorld, "--format", "ndjson", "--record", rec.string(),
                            "--input-timeout", "0"},
                           commands.read_fd);
  ASSERT_TRUE(commands.write("{\"linear\":[0.05,0,0]}\n"));
  // Moving: the recording holds samples with the commanded velocity.
  const bool moving = testing::wait_until(
      [&] {
        std::size_t n = 0;
        for (const auto& j : json_lines(rec))
          n += j.contains("linear") && j["linear"][0] == 0.05 ? 1 : 0;
        return n >= 20;
      },
      20s, 10ms);
  ASSERT_TRUE(moving) << testing::slurp(dir.path / "err");
  live.signal(SIGINT);
  ASSERT_EQ(exit_code(live, 10s), 130) << testing::slurp(dir.path / "err");

  const auto out = json_lines(dir.path / "out");
  ASSERT_FALSE(out.empty());
  EXPECT_EQ(out.back()["linear"], nlohmann::json::parse("[0,0,0]"));
  EXPECT_EQ(out.back()["faults"][0], "stop-requested");
  const auto recorded = json_lines(rec);
  nlohmann::json last;
  for (const auto& j : recorded) {
    if (j.contains("position")) last = j;
  }
  EXPECT_EQ(last["linear"], nlohmann::json::parse("[0,0,0]"));
  EXPECT_NE(testing::slurp(dir.path / "err").find("interrupted"), std::string::npos);
}

TEST(LiveCli, UnopenableInputOrArmIsAnInputError) {
  TempDir dir;
  Child a =
      spawn_mdesc(dir, {"live", kDomain, kWorld, "--input", "replay:/nonexistent/x.trace.ndjson"});
  EXPECT_EQ(exit_code(a, 20s), 2);
  const std::string err_a = testing::slurp(dir.path / "err");
  EXPECT_NE(err_a.find("mdesc: error: cannot open input 'replay:/nonexistent/x.trace.ndjson': "),
            std::string::npos)
      << err_a;
  EXPECT_NE(err_a.find("[MD0901]"), std::string::npos) << err_a;
  // A replay whose commit is not applicable is refused before the arm moves, naming the line.
  const auto bad = dir.path / "bad.trace.ndjson";
  std::ofstream(bad) << "{\"t\":0,\"position\":[0.5,0.25,0.3],\"linear\":[0,0,-0.1]}\n"
                        "{\"t\":0.01,\"commit\":\"place sponge1 table1 jaco\"}\n";
  Child c = spawn_mdesc(dir, {"live", kDomain, kWorld, "--input", "replay:" + bad.string()});
  EXPECT_EQ(exit_code(c, 20s), 2);
  const std::string err_c = testing::slurp(dir.path / "err");
  EXPECT_NE(
      err_c.find(
          "bad.trace.ndjson:2:1: error: commit: 'place sponge1 table1 jaco' is not applicable"),
      std::string::npos)
      << err_c;
  Child b = spawn_mdesc(dir, {"live", kDomain, kWorld, "--arm", "robot"});
  EXPECT_EQ(exit_code(b, 20s), 2);
  const std::string err_b = testing::slurp(dir.path / "err");
  EXPECT_EQ(err_b,
            "mdesc: error: unknown arm 'robot'; expected sim, ros, ros:ROBOT or none [MD0900]\n");
}

}  // namespace
}  // namespace mdesc::live
