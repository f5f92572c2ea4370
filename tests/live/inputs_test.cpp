// Inputs without hardware (ndjson:-, replay:FILE), the axis mapping, the specs and the recorder.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <nlohmann/json.hpp>

#include "live_test_support.hpp"
#include "mdesc/live/record.hpp"
#include "mdesc/trace/reader.hpp"

namespace mdesc::live {
namespace {

using namespace std::chrono_literals;
using ::testing::HasSubstr;
using testing::KeepingSink;
using testing::MovingEngine;
using testing::Pipe;
using testing::TempDir;

std::unique_ptr<Input> ndjson_on(const Pipe& p) {
  InputOptions o;
  o.stdin_fd = p.read_fd;
  o.stdin_name = "<pipe>";
  auto r = open_input(InputSpec{InputSpec::Kind::kNdjson, {}}, o);
  EXPECT_TRUE(r) << r.error().message;
  return r ? std::move(*r) : nullptr;
}

TEST(LiveNdjson, LatchesTheLastCommandAndCollectsEvents) {
  Pipe p;
  auto in = ndjson_on(p);
  InputPoll poll;
  poll.begin_poll();
  in->poll(Clock::now(), poll);
  EXPECT_FALSE(poll.has_command);
  ASSERT_TRUE(
      p.write("{\"linear\":[0.1,0,0]}\n{\"event\":\"grasp\"}\n"
              "{\"linear\":[0,0.2,0],\"angular\":[0,0,0.3]}\n"
              "{\"t\":1.5,\"event\":\"release\"}\n{\"linear\":[0,0,0.05"));
  const auto now = Clock::now();
  poll.begin_poll();
  in->poll(now, poll);
  EXPECT_EQ(poll.state, InputState::kActive);
  ASSERT_TRUE(poll.has_command);
  EXPECT_TRUE(poll.command.v_B.isApprox(Eigen::Vector3d(0, 0.2, 0)));
  EXPECT_TRUE(poll.command.w_B.isApprox(Eigen::Vector3d(0, 0, 0.3)));
  EXPECT_THAT(poll.events, ::testing::ElementsAre(OperatorEvent::kGrasp, OperatorEvent::kRelease));
  EXPECT_EQ(poll.last_heard, now);
  // Nothing new: the command stays latched, the events are gone.
  poll.begin_poll();
  in->poll(Clock::now(), poll);
  EXPECT_TRUE(poll.command.v_B.isApprox(Eigen::Vector3d(0, 0.2, 0)));
  EXPECT_TRUE(poll.events.empty());
  // The partial line completes; then end of input ends the input with zero.
  ASSERT_TRUE(p.write("]}\n"));
  poll.begin_poll();
  in->poll(Clock::now(), poll);
  EXPECT_TRUE(poll.command.v_B.isApprox(Eigen::Vector3d(0, 0, 0.05)));
  EXPECT_TRUE(poll.command.w_B.isZero());
  p.close_write();
  poll.begin_poll();
  in->poll(Clock::now(), poll);
  EXPECT_EQ(poll.state, InputState::kEnded);
  EXPECT_FALSE(poll.has_command);
  EXPECT_TRUE(poll.command.is_zero());
  EXPECT_EQ(poll.detail, "end of <pipe>");
}

TEST(LiveNdjson, BadLinesZeroTheCommandAndNameTheLine) {
  Pipe p;
  auto in = ndjson_on(p);
  InputPoll poll;
  ASSERT_TRUE(p.write("{\"linear\":[0.1,0,0]}\n\n{\"linear\":[1e999,0,0]}\n"));
  poll.begin_poll();
  in->poll(Clock::now(), poll);
  EXPECT_TRUE(poll.invalid);
  EXPECT_TRUE(poll.command.is_zero());
  ASSERT_EQ(poll.notices.size(), 1u);
  EXPECT_EQ(poll.notices[0], "<pipe>:3: not a JSON value");

  const std::pair<const char*, const char*> cases[] = {
      {"[1,2]", "expected a JSON object"},
      {"{\"linear\":[1,2]}", "\"linear\" needs 3 numbers, got 2"},
      {"{\"linear\":[1,\"a\",2]}", "\"linear\"[1] is not a number"},
      {"{\"angular\":0}", "\"angular\" must be an array of 3 numbers"},
      {"{\"event\":\"grab\"}", "\"event\" must be \"grasp\" or \"release\", got \"grab\""},
      {"{\"liner\":[0,0,0]}", "unknown field \"liner\""},
      {"{\"t\":\"x\"}", "\"t\" must be a finite number"},
  };
  std::uint64_t line = 3;
  for (const auto& [text, message] : cases) {
    ASSERT_TRUE(p.write("{\"linear\":[0.1,0,0]}\n"));
    ASSERT_TRUE(p.write(std::string(text) + "\n"));
    line += 2;
    poll.begin_poll();
    in->poll(Clock::now(), poll);
    EXPECT_TRUE(poll.invalid) << text;
    EXPECT_TRUE(poll.command.is_zero()) << text;
    ASSERT_EQ(poll.notices.size(), 1u) << text;
    EXPECT_EQ(poll.notices[0], "<pipe>:" + std::to_string(line) + ": " + message);
  }
  // A good line recovers.
  ASSERT_TRUE(p.write("{\"linear\":[0.1,0,0]}\n"));
  poll.begin_poll();
  in->poll(Clock::now(), poll);
  EXPECT_FALSE(poll.invalid);
  EXPECT_FALSE(poll.command.is_zero());
}

TEST(LiveNdjson, OverlongLineIsRejectedOnce) {
  Pipe p;
  auto in = ndjson_on(p);
  InputPoll poll;
  std::thread writer([&] {
    const std::string big(3u << 20, ' ');
    (void)p.write("{\"linear\":[0.1,0,0]," + big + "}\n{\"linear\":[0,0.1,0]}\n");
  });
  // The line is longer than the pipe buffer: poll until the writer is done and it is consumed.
  std::vector<std::string> notices;
  testing::wait_until(
      [&] {
        poll.begin_poll();
        in->poll(Clock::now(), poll);
        notices.insert(notices.end(), poll.notices.begin(), poll.notices.end());
        return poll.has_command && poll.command.v_B.y() == 0.1;
      },
      5s, 1ms);
  writer.join();
  ASSERT_EQ(notices.size(), 1u);
  EXPECT_EQ(notices[0], "<pipe>:1: line too long");
  EXPECT_DOUBLE_EQ(poll.command.v_B.y(), 0.1);
}

std::filesystem::path write_file(const TempDir& d, const std::string& name,
                                 const std::string& text) {
  const auto path = d.path / name;
  std::ofstream(path) << text;
  return path;
}

TEST(LiveReplay, PlaysTheTraceOnTheLoopClock) {
  TempDir d;
  const auto path = write_file(d, "walk.trace.ndjson",
                               "{\"mdesc_trace\":1,\"period\":0.01}\n"
                               "{\"t\":10.0,\"position\":[0,0,0],\"linear\":[0.1,0,0]}\n"
                               "{\"t\":10.05,\"event\":\"grasp\"}\n"
                               "{\"t\":10.1,\"position\":[0,0,0],\"linear\":[0,0.1,0]}\n"
                               "{\"t\":10.1,\"commit\":\"pick a b c\",\"label\":\"x\"}\n"
                               "{\"t\":10.2,\"position\":[0,0,0],\"linear\":[0,0,0.1],"
                               "\"angular\":[0.1,0,0]}\n");
  auto r = open_input(InputSpec{InputSpec::Kind::kReplay, path.string()}, {});
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_THAT((*r)->describe(), HasSubstr("walk.trace.ndjson"));
  InputPoll poll;
  const auto t0 = Clock::now();
  auto at = [&](double s) {
    poll.begin_poll();
    (*r)->poll(t0 + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s)),
               poll);
  };
  at(0.0);  // times are relative to the first timed line (t = 10.0)
  EXPECT_TRUE(poll.command.v_B.isApprox(Eigen::Vector3d(0.1, 0, 0)));
  at(0.04);
  EXPECT_TRUE(poll.events.empty());
  at(0.06);
  EXPECT_THAT(poll.events, ::testing::ElementsAre(OperatorEvent::kGrasp));
  EXPECT_TRUE(poll.command.v_B.isApprox(Eigen::Vector3d(0.1, 0, 0)));
  at(0.15);
  EXPECT_TRUE(poll.command.v_B.isApprox(Eigen::Vector3d(0, 0.1, 0)));
  at(0.2);
  EXPECT_TRUE(poll.command.w_B.isApprox(Eigen::Vector3d(0.1, 0, 0)));
  EXPECT_EQ(poll.state, InputState::kActive);
  at(0.215);  // the last command holds for one period
  EXPECT_EQ(poll.state, InputState::kEnded);
  EXPECT_TRUE(poll.command.is_zero());
}

TEST(LiveReplay, ReportsBadTracesWithFileAndLine) {
  TempDir d;
  const std::string ok = R"({"t":0,"position":[0,0,0],"linear":[0,0,0]})"
                         "\n";
  // The trace module's reader validates (the same rules as score); the input names the place.
  // A file is read to its end at open, so that a bad line halfway stops the run before the
  // arm moves instead of leaving the loop with a lost input.
  struct Case {
    std::string text, place, words;
  } cases[] = {
      {ok + R"({"t":0.2,"position":[0,0,0],"linear":[0,0,0]})"
            "\n"
            R"({"t":0.1,"position":[0,0,0],"linear":[0,0,0]})"
            "\n",
       "bad.ndjson:3:", "time goes backwards"},
      {ok + R"({"position":[0,0,0],"linear":[0,0,0]})"
            "\n",
       "bad.ndjson:2:", "\"t\""},
      {ok + R"({"t":0.1,"position":[0,0,0],"linear":[0,0]})"
            "\n",
       "bad.ndjson:2:", "linear"},
  };
  for (const auto& c : cases) {
    const auto path = write_file(d, "bad.ndjson", c.text);
    auto r = open_input(InputSpec{InputSpec::Kind::kReplay, path.string()}, {});
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error().id, diag::DiagId::TraceBadRecord);
    EXPECT_THAT(r.error().message, HasSubstr((d.path / c.place).string()));
    EXPECT_THAT(r.error().message, HasSubstr(c.words));
  }
  // Unusable at open: missing file, bad first line, no timed line.
  const auto replay_failure = [](const std::filesystem::path& path) {
    auto r = open_input(InputSpec{InputSpec::Kind::kReplay, path.string()}, {});
    EXPECT_FALSE(r) << path;
    return r ? diag::Diagnostic{} : r.error();
  };
  const diag::Diagnostic missing = replay_failure(d.path / "nope.ndjson");
  EXPECT_EQ(missing.id, diag::DiagId::FileUnavailable);
  EXPECT_THAT(missing.message, HasSubstr("nope.ndjson"));
  const auto v2 = write_file(d, "v2.ndjson", "{\"mdesc_trace\":2}\n" + ok);
  EXPECT_THAT(replay_failure(v2).message, HasSubstr("v2.ndjson:1:"));
  const auto empty = write_file(d, "empty.ndjson", "{\"mdesc_trace\":1}\n\n");
  const diag::Diagnostic untimed = replay_failure(empty);
  EXPECT_EQ(untimed.id, diag::DiagId::TraceBadRecord);
  EXPECT_THAT(untimed.message, HasSubstr("the trace has no timed line"));
}

TEST(LiveReplay, ReadsCsvTraces) {
  TempDir d;
  const auto path =
      write_file(d, "walk.trace.csv",
                 "t,x,y,z,vx,vy,vz,event\n0,0,0,0,0.1,0,0,\n0.05,0,0,0,0.1,0,0,grasp\n"
                 "0.1,0,0,0,0,0.2,0,\n");
  auto r = open_input(InputSpec{InputSpec::Kind::kReplay, path.string()}, {});
  ASSERT_TRUE(r) << r.error().message;
  InputPoll poll;
  const auto t0 = Clock::now();
  poll.begin_poll();
  (*r)->poll(t0, poll);
  EXPECT_TRUE(poll.command.v_B.isApprox(Eigen::Vector3d(0.1, 0, 0)));
  poll.begin_poll();
  (*r)->poll(t0 + 105ms, poll);
  EXPECT_EQ(poll.state, InputState::kActive) << poll.detail;
  EXPECT_TRUE(poll.command.v_B.isApprox(Eigen::Vector3d(0, 0.2, 0)))
      << poll.command.v_B.transpose();
  EXPECT_THAT(poll.events, ::testing::ElementsAre(OperatorEvent::kGrasp));
}

/// The message of a parser's failure, with its code checked to be MD0900; "" if it parsed.
template <class T>
std::string bad_value(const diag::Expected<T>& parsed) {
  if (parsed) return "";
  EXPECT_EQ(parsed.error().id, diag::DiagId::BadOptionValue) << parsed.error().message;
  return parsed.error().message;
}

TEST(LiveAxisMap, ParsesFormatsAndRejects) {
  const auto def = parse_axis_map("z,-x,y,rz,-rx,ry");
  ASSERT_TRUE(def) << def.error().message;
  EXPECT_EQ(def->source, AxisMap{}.source);
  EXPECT_EQ(def->sign, AxisMap{}.sign);
  EXPECT_EQ(AxisMap{}.to_string(), "z,-x,y,rz,-rx,ry");
  const auto m = parse_axis_map(" x , +y,-z,rx,ry,-rz");
  ASSERT_TRUE(m);
  EXPECT_EQ(m->to_string(), "x,y,-z,rx,ry,-rz");
  EXPECT_EQ(bad_value(parse_axis_map("x,y,z")),
            "axis map 'x,y,z' has 3 entries; it needs 6 (vx,vy,vz,wx,wy,wz)");
  EXPECT_EQ(bad_value(parse_axis_map("x,x,z,rx,ry,rz")),
            "axis map 'x,x,z,rx,ry,rz': device axis 'x' is used twice");
  EXPECT_EQ(bad_value(parse_axis_map("x,y,w,rx,ry,rz")),
            "axis map 'x,y,w,rx,ry,rz': 'w' is not a device axis (x y z rx ry rz)");
  EXPECT_EQ(bad_value(parse_axis_map("x,y,z,rx,ry,rz,x")),
            "axis map 'x,y,z,rx,ry,rz,x' has more than 6 entries");
}

TEST(LiveSpacenavMapping, DefaultIsSpacenavNodeConvention) {
  SpacenavOptions o;
  o.full_scale = 400;
  o.shaping.dead_zone = 0;
  o.shaping.linear_scale = 1;
  o.shaping.angular_scale = 1;
  // Device: x right, y up, z away from the user (docs/live.md).
  const Twist v = map_spacenav_motion({100, -200, 300, 40, -80, 120}, o);
  // vx = z, vy = -x, vz = y, wx = rz, wy = -rx, wz = ry (all / full scale).
  EXPECT_TRUE(v.v_B.isApprox(Eigen::Vector3d(0.75, -0.25, -0.5)));
  EXPECT_TRUE(v.w_B.isApprox(Eigen::Vector3d(0.3, -0.1, -0.2)));
  // Beyond full scale saturates at the scale.
  o.shaping.linear_scale = 0.2;
  EXPECT_NEAR(map_spacenav_motion({0, 0, 4000, 0, 0, 0}, o).v_B.x(), 0.2, 1e-12);
}

TEST(LiveShaping, DeadZoneScaleAndOperatorRotation) {
  CommandShaping s;
  s.dead_zone = 0.1;
  s.linear_scale = 0.2;
  s.angular_scale = 0.5;
  EXPECT_TRUE(s.shape({0.09, -0.05, 0.0, 0.1, 0, 0}).is_zero());
  // Continuous at the edge, full scale at full deflection.
  EXPECT_NEAR(s.shape({0.55, 0, 0, 0, 0, 0}).v_B.x(), 0.2 * 0.5, 1e-12);
  EXPECT_NEAR(s.shape({-1, 0, 0, 0, 0, 0}).v_B.x(), -0.2, 1e-12);
  EXPECT_NEAR(s.shape({0, 0, 0, 0, 0, 1}).w_B.z(), 0.5, 1e-12);
  // Operator facing the base's -y: R_BO is +90 deg about z, so forward (x_O) is y_B.
  s.q_BO = Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()));
  const Twist v = s.shape({1, 0, 0, 1, 0, 0});
  EXPECT_TRUE(v.v_B.isApprox(Eigen::Vector3d(0, 0.2, 0)));
  EXPECT_TRUE(v.w_B.isApprox(Eigen::Vector3d(0, 0.5, 0)));
}

TEST(LiveSpecs, ParseInputAndArm) {
  EXPECT_EQ(parse_input_spec("spacenav")->kind, InputSpec::Kind::kSpacenav);
  EXPECT_EQ(parse_input_spec("ros")->kind, InputSpec::Kind::kRos);
  EXPECT_EQ(parse_input_spec("ndjson:-")->kind, InputSpec::Kind::kNdjson);
  const auto r = parse_input_spec("replay:a/b.ndjson");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->argument, "a/b.ndjson");
  EXPECT_EQ(bad_value(parse_input_spec("replay:")),
            "unknown input 'replay:'; expected spacenav, ros, keyboard, ndjson:- or replay:FILE");
  EXPECT_EQ(bad_value(parse_input_spec("joystick")),
            "unknown input 'joystick'; expected spacenav, ros, keyboard, ndjson:- or replay:FILE");

  EXPECT_EQ(parse_arm_spec("sim")->kind, ArmSpec::Kind::kSim);
  EXPECT_EQ(parse_arm_spec("none")->kind, ArmSpec::Kind::kNone);
  EXPECT_EQ(parse_arm_spec("ros")->robot, "");
  EXPECT_EQ(parse_arm_spec("ros:j2s7s300")->robot, "j2s7s300");
  EXPECT_EQ(bad_value(parse_arm_spec("ros:a/b")),
            "robot name 'a/b' may only hold letters, digits and '_'");
  EXPECT_EQ(bad_value(parse_arm_spec("jaco")),
            "unknown arm 'jaco'; expected sim, ros, ros:ROBOT or none");
}

TEST(LiveRecorder, EveryCycleIsATraceLineFlushedAtOnce) {
  TempDir d;
  const auto path = d.path / "live.trace.ndjson";
  std::FILE* f = std::fopen(path.c_str(), "w");
  ASSERT_NE(f, nullptr);
  Pipe p;
  auto in = ndjson_on(p);
  ASSERT_TRUE(p.write("{\"linear\":[0.1,0,0]}\n"));
  SimArmOptions sim;
  auto arm = make_sim_arm(sim);
  MovingEngine engine;
  TraceRecorder rec(f, {.period = 0.01, .world = "kitchen.world.json"});
  KeepingSink check;
  std::size_t mismatches = 0;
  // Runs after the recorder in the same cycle: the file must already hold this cycle.
  check.each = [&](const testing::KeptCycle& c) {
    if (c.ordinal == 5) (void)p.write("{\"event\":\"grasp\"}\n");
    if (testing::read_lines(path).size() != 1 + rec.samples() + (c.ordinal >= 6 ? 2 : 0)) {
      ++mismatches;
    }
    return true;
  };
  CycleSink* sinks[] = {&rec, &check};
  LoopOptions o;
  o.duration = 0.1;
  o.safety.input_timeout = 0;
  std::atomic<int> stop{0};
  const LoopReport r = run_loop(*in, *arm, engine, sinks, o, stop);
  std::fclose(f);
  EXPECT_EQ(mismatches, 0u);

  const auto lines = testing::read_lines(path);
  ASSERT_EQ(lines.size(), 1 + r.cycles + 2);  // header, samples, the grasp and its commit
  EXPECT_EQ(lines[0], R"({"mdesc_trace":1,"world":"kitchen.world.json","period":0.01})");
  EXPECT_EQ(lines[1], R"({"t":0,"position":[0.2,0,0.4],"linear":[0.1,0,0],"angular":[0,0,0],)"
                      R"("orientation":[0,0,0,1]})");
  double prev_t = -1, x = 0;
  int events = 0, commits = 0;
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const auto j = nlohmann::json::parse(lines[i]);
    ASSERT_TRUE(j.contains("t"));
    EXPECT_GE(j["t"].get<double>(), prev_t);
    prev_t = j["t"].get<double>();
    if (j.contains("event")) {
      EXPECT_EQ(j["event"], "grasp");
      ++events;
    } else if (j.contains("commit")) {
      EXPECT_EQ(j["commit"], "move");
      ++commits;
    } else {
      for (const char* k : {"position", "linear", "angular", "orientation"}) {
        EXPECT_TRUE(j.contains(k)) << lines[i];
      }
      x = j["position"][0].get<double>();
    }
  }
  EXPECT_EQ(events, 1);
  EXPECT_EQ(commits, 1);
  // score and eval read it with the trace module's reader, unchanged and without errors.
  auto back = trace::open_trace(path.string());
  ASSERT_TRUE(back.reader) << trace::to_string(back.error);
  trace::TraceRecord record;
  std::size_t read_samples = 0, read_lines = 0;
  for (;;) {
    const auto st = back.reader->next(record);
    ASSERT_NE(st, trace::ReadStatus::kError) << trace::to_string(back.reader->error());
    if (st == trace::ReadStatus::kEnd) break;
    ++read_lines;
    if (record.has_sample) ++read_samples;
  }
  EXPECT_EQ(read_samples, r.cycles);
  EXPECT_EQ(read_lines, lines.size() - 1);
  ASSERT_TRUE(back.reader->header());
  EXPECT_EQ(back.reader->header()->world, "kitchen.world.json");
  // 0.1 m/s until the first zero cycle (t = 0.1 s unless a deadline was missed).
  const auto first_zero = std::find_if(check.cycles.begin(), check.cycles.end(), [](const auto& c) {
    return c.rec.input.velocity.is_zero();
  });
  ASSERT_NE(first_zero, check.cycles.end());
  EXPECT_NEAR(first_zero->rec.input.t, 0.1, 0.025);
  EXPECT_NEAR(x, 0.2 + 0.1 * first_zero->rec.input.t, 1e-9);
}

TEST(LiveRecorder, WriteFailureStopsTheLoop) {
  std::FILE* f = std::fopen("/dev/full", "w");
  if (!f) GTEST_SKIP() << "no /dev/full on this system";
  testing::ScriptedArm arm;
  Pipe p;
  auto in = ndjson_on(p);
  MovingEngine engine;
  TraceRecorder rec(f, {});
  CycleSink* sinks[] = {&rec};
  std::atomic<int> stop{0};
  const LoopReport r = run_loop(*in, arm, engine, sinks, {}, stop);
  std::fclose(f);
  EXPECT_EQ(r.reason, StopReason::kSinkFailed);
  EXPECT_THAT(r.detail, HasSubstr("cannot write the trace"));
  EXPECT_GE(arm.stops, 1);
}

TEST(LiveRecorder, SampleFormatHasNoNegativeZeroOrNonFinite) {
  CycleInput s;
  s.t = 0.03;
  s.pose.p_BE = {-0.0, 1.0 / 3.0, std::numeric_limits<double>::infinity()};
  s.velocity.v_B = {-0.0, 0, 0};
  EXPECT_EQ(format_trace_sample(s),
            R"({"t":0.03,"position":[0,0.3333333333333333,null],"linear":[0,0,0],)"
            R"("angular":[0,0,0],"orientation":[0,0,0,1]})");
}

}  // namespace
}  // namespace mdesc::live
