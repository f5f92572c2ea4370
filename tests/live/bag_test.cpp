// `mdesc live --record-bag`, read back with Debian's real rosbag tools (`rosbag info`,
// `rosbag reindex`, python3-rosbag through bag_dump.py): a replayed trace through the sim arm
// gives one message per cycle on each topic, matching the trace and the ndjson output; a run
// killed with SIGKILL leaves a bag that reindexes to every cycle but at most the last.
#include "mdesc/live/bag.hpp"

#include <gtest/gtest.h>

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
using testing::kWorld;
using testing::spawn_mdesc;
using testing::TempDir;

const std::string kBagDump = std::string(MDESC_SOURCE_DIR) + "/tests/live/bag_dump.py";
const std::string kCommand = "/mdesc/command";
const std::string kVelocity = "/j2n6s300_driver/in/cartesian_velocity";
const std::string kPose = "/j2n6s300_driver/out/tool_pose";
const std::string kIntention = "/mdesc/intention";

struct ToolRun {
  int exit = -1;
  std::string out, err;
};

/// Runs a ROS tool to completion, stdout and stderr apart, ROS_HOME in `dir`.
ToolRun run_tool(const TempDir& dir, const std::vector<std::string>& args) {
  static int serial = 0;
  const std::string name = "tool" + std::to_string(++serial);
  std::vector<std::string> argv{"/bin/sh", "-c", "exec \"$0\" \"$@\" 2>\"$TOOL_ERR\""};
  argv.insert(argv.end(), args.begin(), args.end());
  Child c = Child::spawn(argv,
                         {"TOOL_ERR=" + (dir.path / (name + ".err")).string(),
                          "ROS_HOME=" + (dir.path / "ros").string()},
                         dir.path, dir.path / (name + ".out"));
  ToolRun r;
  r.exit = exit_code(c, 120s);
  r.out = testing::slurp(dir.path / (name + ".out"));
  r.err = testing::slurp(dir.path / (name + ".err"));
  return r;
}

/// Why the bag tests cannot run here, or empty.
std::string why_no_bags(const TempDir& dir) {
  if (!built_with_rosbag()) return "built without ROS 1's rosbag_storage (librosbag-storage-dev)";
  if (!testing::find_program("rosbag")) return "rosbag is not installed (Debian: python3-rosbag)";
  if (run_tool(dir, {"/usr/bin/python3", "-c", "import rosbag"}).exit != 0)
    return "python3-rosbag is not installed";
  return {};
}

#define SKIP_WITHOUT_BAGS(dir)                                  \
  if (const std::string why = why_no_bags(dir); !why.empty()) { \
    GTEST_SKIP() << why;                                        \
  }

/// The bag's messages per topic, in bag-time order (bag_dump.py).
struct Bag {
  nlohmann::json topics;
  std::map<std::string, std::vector<nlohmann::json>> messages;  ///< each {"t_ns", "msg"}
};

Bag dump_bag(const TempDir& dir, const std::filesystem::path& bag) {
  const ToolRun r = run_tool(dir, {"/usr/bin/python3", kBagDump, bag.string()});
  EXPECT_EQ(r.exit, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out, nullptr, false);
  Bag out;
  if (!j.is_object()) {
    ADD_FAILURE() << "bag_dump.py printed no JSON: " << r.out << r.err;
    return out;
  }
  out.topics = j["topics"];
  for (const auto& m : j["messages"]) out.messages[m["topic"].get<std::string>()].push_back(m);
  return out;
}

/// The trace's sample lines (the recording of --record).
std::vector<nlohmann::json> samples_of(const std::filesystem::path& trace) {
  std::vector<nlohmann::json> s;
  for (auto& j : json_lines(trace)) {
    if (j.contains("position")) s.push_back(std::move(j));
  }
  return s;
}

void expect_vec3(const nlohmann::json& xyz, const nlohmann::json& v, double tol,
                 const std::string& what) {
  for (int i = 0; i < 3; ++i) {
    const char* axis = i == 0 ? "x" : i == 1 ? "y" : "z";
    EXPECT_NEAR(xyz[axis].get<double>(), v[i].get<double>(), tol) << what << " " << axis;
  }
}

void expect_pose_velocity(const nlohmann::json& pv, const nlohmann::json& linear,
                          const nlohmann::json& angular) {
  const char* names[] = {"twist_linear_x",  "twist_linear_y",  "twist_linear_z",
                         "twist_angular_x", "twist_angular_y", "twist_angular_z"};
  for (int i = 0; i < 6; ++i) {
    const double want = i < 3 ? linear[i].get<double>() : angular[i - 3].get<double>();
    EXPECT_NEAR(pv[names[i]].get<double>(), want, 1e-6) << names[i];  // float32 on the wire
  }
}

long long unix_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

TEST(LiveBag, EveryCycleOfAReplayIsInTheBagWithTheTracesValues) {
  TempDir dir;
  SKIP_WITHOUT_BAGS(dir);
  // 1 s of a steady command that moves and turns the sim arm.
  const auto trace = dir.path / "moving.trace.ndjson";
  {
    std::ofstream out(trace);
    out << "{\"mdesc_trace\":1,\"period\":0.01}\n";
    for (int k = 0; k < 100; ++k) {
      out << "{\"t\":" << 0.01 * k
          << ",\"position\":[0.3,0,0.4],\"linear\":[0.04,-0.02,0.01],\"angular\":[0,0,0.1]}\n";
    }
  }
  const auto rec = dir.path / "rec.trace.ndjson";
  const auto bag = dir.path / "rec.bag";
  const long long started_ns = unix_ns();
  Child live =
      spawn_mdesc(dir, {"live", kDomain, kWorld, "--input", "replay:" + trace.string(), "--format",
                        "ndjson", "--record", rec.string(), "--record-bag", bag.string()});
  ASSERT_EQ(exit_code(live, 30s), 0) << testing::slurp(dir.path / "err");
  const long long ended_ns = unix_ns();
  const auto samples = samples_of(rec);
  const auto printed = testing::read_lines(dir.path / "out");
  ASSERT_GE(samples.size(), 60u);
  ASSERT_EQ(printed.size(), samples.size()) << "the sim arm has a pose in every cycle";

  // rosbag info: the four topics, their types, one message per recorded cycle.
  const ToolRun info = run_tool(dir, {*testing::find_program("rosbag"), "info", bag.string()});
  ASSERT_EQ(info.exit, 0) << info.err;
  const std::pair<std::string, std::string> expected[] = {{kCommand, "geometry_msgs/TwistStamped"},
                                                          {kVelocity, "kinova_msgs/PoseVelocity"},
                                                          {kPose, "geometry_msgs/PoseStamped"},
                                                          {kIntention, "std_msgs/String"}};
  for (const auto& [topic, type] : expected) {
    const auto at = info.out.find(topic + " ");
    ASSERT_NE(at, std::string::npos) << topic << " missing from\n" << info.out;
    std::istringstream line(info.out.substr(at, info.out.find('\n', at) - at));
    std::string name, msgs, colon, listed_type;
    std::size_t count = 0;
    line >> name >> count >> msgs >> colon >> listed_type;
    EXPECT_EQ(count, samples.size()) << topic;
    EXPECT_EQ(msgs, "msgs");
    EXPECT_EQ(listed_type, type) << topic;
  }

  const Bag b = dump_bag(dir, bag);
  ASSERT_EQ(b.topics.size(), 4u) << b.topics.dump();
  for (const auto& [topic, type] : expected) {
    EXPECT_EQ(b.topics[topic]["type"], type);
    ASSERT_EQ(b.messages.at(topic).size(), samples.size()) << topic;
  }
  const auto& command = b.messages.at(kCommand);
  const auto& velocity = b.messages.at(kVelocity);
  const auto& pose = b.messages.at(kPose);
  const auto& intention = b.messages.at(kIntention);

  // Every cycle: the intention is the ndjson line, all four share the cycle's stamp, and the
  // stamps are the trace's nominal times on the wall clock of the run.
  const long long t0_ns = pose[0]["t_ns"].get<long long>();
  EXPECT_GE(t0_ns, started_ns - 1'000'000'000LL);
  EXPECT_LE(t0_ns, ended_ns);
  const double trace_t0 = samples[0]["t"].get<double>();
  for (std::size_t i = 0; i < samples.size(); ++i) {
    EXPECT_EQ(intention[i]["msg"]["data"].get<std::string>(), printed[i]) << "cycle " << i;
    const long long t_ns = pose[i]["t_ns"].get<long long>();
    EXPECT_EQ(pose[i]["msg"]["header"]["stamp"].get<long long>(), t_ns);
    EXPECT_EQ(command[i]["msg"]["header"]["stamp"].get<long long>(), t_ns);
    EXPECT_EQ(velocity[i]["t_ns"].get<long long>(), t_ns);
    EXPECT_EQ(intention[i]["t_ns"].get<long long>(), t_ns);
    const double dt = samples[i]["t"].get<double>() - trace_t0;
    EXPECT_NEAR(static_cast<double>(t_ns - t0_ns), dt * 1e9, 10.0) << "cycle " << i;
  }

  // One moving, fault-free cycle in detail against its trace line.
  std::size_t k = samples.size();
  for (std::size_t i = samples.size() / 2; i < samples.size(); ++i) {  // the pose has moved
    const auto line = nlohmann::json::parse(printed[i]);
    if (line["faults"].empty() && samples[i]["linear"] != nlohmann::json::parse("[0,0,0]")) {
      k = i;
      break;
    }
  }
  ASSERT_LT(k, samples.size()) << "no moving cycle in the second half of the replay";
  const auto& s = samples[k];
  const auto& p = pose[k]["msg"];
  EXPECT_EQ(p["header"]["frame_id"], "j2n6s300_link_base");
  expect_vec3(p["pose"]["position"], s["position"], 1e-12, "position");
  const auto& q = p["pose"]["orientation"];
  const auto& sq = s["orientation"];
  ASSERT_TRUE(sq.is_array()) << s.dump();
  EXPECT_NEAR(q["x"].get<double>(), sq[0].get<double>(), 1e-12);
  EXPECT_NEAR(q["y"].get<double>(), sq[1].get<double>(), 1e-12);
  EXPECT_NEAR(q["z"].get<double>(), sq[2].get<double>(), 1e-12);
  EXPECT_NEAR(q["w"].get<double>(), sq[3].get<double>(), 1e-12);
  expect_pose_velocity(velocity[k]["msg"], s["linear"], s["angular"]);
  // Unclamped and fault-free: the operator's command is what the arm was sent.
  EXPECT_EQ(command[k]["msg"]["header"]["frame_id"], "j2n6s300_link_base");
  expect_vec3(command[k]["msg"]["twist"]["linear"], s["linear"], 1e-12, "command linear");
  expect_vec3(command[k]["msg"]["twist"]["angular"], s["angular"], 1e-12, "command angular");
}

TEST(LiveBag, AKilledRunReindexesToAllButAtMostTheLastCycle) {
  TempDir dir;
  SKIP_WITHOUT_BAGS(dir);
  testing::Pipe commands;
  const auto rec = dir.path / "rec.trace.ndjson";
  const auto bag = dir.path / "rec.bag";
  Child live = spawn_mdesc(dir,
                           {"live", kDomain, kWorld, "--format", "ndjson", "--record", rec.string(),
                            "--record-bag", bag.string(), "--input-timeout", "0"},
                           commands.read_fd);
  ASSERT_TRUE(commands.write("{\"linear\":[0.05,0,0]}\n"));
  ASSERT_TRUE(testing::wait_until([&] { return samples_of(rec).size() >= 80; }, 20s, 10ms))
      << testing::slurp(dir.path / "err");
  live.signal(SIGKILL);
  ASSERT_TRUE(live.reap(5s));
  const auto samples = samples_of(rec);
  const auto printed = testing::read_lines(dir.path / "out");

  // No index: the real tools refuse the bag until it is reindexed.
  const std::string rosbag = *testing::find_program("rosbag");
  const ToolRun before = run_tool(dir, {rosbag, "info", bag.string()});
  EXPECT_NE(before.exit, 0);
  EXPECT_NE(before.err.find("bag unindexed"), std::string::npos) << before.out << before.err;
  const ToolRun reindex = run_tool(dir, {rosbag, "reindex", bag.string()});
  ASSERT_EQ(reindex.exit, 0) << reindex.out << reindex.err;

  Bag b = dump_bag(dir, bag);  // [] below: a missing topic counts 0
  const std::size_t cycles = b.messages[kIntention].size();
  EXPECT_LE(cycles, samples.size());
  EXPECT_GE(cycles + 1, samples.size()) << "more than the last cycle was lost";
  for (const auto& topic : {kCommand, kVelocity, kPose}) {
    EXPECT_EQ(b.messages[topic].size(), cycles) << topic << ": cycles are whole chunks";
  }
  ASSERT_GT(cycles, 0u);
  const std::size_t last = cycles - 1;
  EXPECT_EQ(b.messages[kIntention][last]["msg"]["data"].get<std::string>(), printed[last]);
  expect_vec3(b.messages[kPose][last]["msg"]["pose"]["position"], samples[last]["position"], 1e-12,
              "position");
  expect_pose_velocity(b.messages[kVelocity][last]["msg"], samples[last]["linear"],
                       samples[last].value("angular", nlohmann::json::parse("[0,0,0]")));
}

TEST(LiveBag, TheRecorderNamesTopicsAfterTheRobotAndSkipsUnknownPoses) {
  TempDir dir;
  SKIP_WITHOUT_BAGS(dir);
  const auto path = dir.path / "lib.bag";
  auto opened = BagRecorder::open(path.string(), {.robot = "m1n6s200"});
  ASSERT_TRUE(opened) << opened.error().message;
  BagRecorder* bag = opened->get();
  CycleRecord c;
  c.input.velocity.v_B = {0.01, 0.02, 0.03};
  c.requested.v_B = {0.5, 0, 0};  // before the clamp
  c.input.pose.p_BE = {0.1, 0.2, 0.3};
  for (int k = 0; k < 3; ++k) {
    c.input.t = 0.01 * k;
    c.pose_valid = k != 1;  // the arm has not reported a pose in cycle 1
    const diag::Status recorded = bag->record(c, "line " + std::to_string(k));
    ASSERT_TRUE(recorded) << recorded.error().message;
  }
  EXPECT_EQ(bag->cycles(), 3u);
  const diag::Status closed = bag->close();
  ASSERT_TRUE(closed) << closed.error().message;
  const diag::Status after = bag->record(c, "after close");
  ASSERT_FALSE(after);
  EXPECT_EQ(after.error().id, diag::DiagId::FileUnavailable);
  EXPECT_EQ(after.error().message, "the bag is closed");
  EXPECT_EQ(bag->record(c, "again").error().message, "the bag is closed") << "the first failure";

  const BagTopics names = bag_topics({.robot = "m1n6s200"});
  EXPECT_EQ(names.velocity, "/m1n6s200_driver/in/cartesian_velocity");
  EXPECT_EQ(names.pose, "/m1n6s200_driver/out/tool_pose");
  Bag b = dump_bag(dir, path);
  EXPECT_EQ(b.messages[names.command].size(), 3u);
  EXPECT_EQ(b.messages[names.velocity].size(), 3u);
  EXPECT_EQ(b.messages[names.intention].size(), 3u);
  ASSERT_EQ(b.messages[names.pose].size(), 2u);
  EXPECT_EQ(b.messages[names.intention][2]["msg"]["data"], "line 2");
  EXPECT_EQ(b.messages[names.pose][1]["msg"]["header"]["frame_id"], "m1n6s200_link_base");
  EXPECT_EQ(b.messages[names.pose][1]["t_ns"].get<long long>() -
                b.messages[names.pose][0]["t_ns"].get<long long>(),
            20'000'000LL);
  EXPECT_EQ(b.messages[names.command][0]["msg"]["twist"]["linear"]["x"], 0.5);
  EXPECT_NEAR(b.messages[names.velocity][0]["msg"]["twist_linear_z"].get<double>(), 0.03, 1e-7);
}

TEST(LiveBag, AnUnwritableBagOrABuildWithoutRosIsAnInputError) {
  TempDir dir;
  Child live = spawn_mdesc(dir, {"live", kDomain, kWorld, "--input", "replay:" + testing::kTrace,
                                 "--record-bag", "/nonexistent/dir/x.bag"});
  EXPECT_EQ(exit_code(live, 20s), 2);
  const std::string err = testing::slurp(dir.path / "err");
  if (built_with_rosbag()) {
    EXPECT_NE(err.find("--record-bag: cannot write '/nonexistent/dir/x.bag'"), std::string::npos)
        << err;
    EXPECT_NE(err.find("[MD0901]\n"), std::string::npos) << "rosbag_storage's exception: " << err;
  } else {
    EXPECT_NE(err.find("--record-bag needs a build with ROS 1"), std::string::npos) << err;
    EXPECT_NE(err.find("[MD0903]\n"), std::string::npos) << err;
  }
  EXPECT_EQ(testing::slurp(dir.path / "out"), "") << "nothing ran";
}

}  // namespace
}  // namespace mdesc::live
