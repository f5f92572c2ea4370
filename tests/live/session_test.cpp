// live::Session, one run of `mdesc live` put together, and live::CycleText, what it shows.
#include "mdesc/live/session.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>

#include "mdesc/live/cycle_text.hpp"
#include "recognize/kitchen.hpp"
#include "support/paths.hpp"

namespace mdesc::live {
namespace {

using recognize::Kitchen;

std::unique_ptr<Session> prepared(SessionConfig c) {
  auto s = Session::prepare(std::move(c));
  EXPECT_TRUE(s) << s.error().message;
  return s ? std::move(*s) : nullptr;
}

/// The message of a failed status, "" for success.
std::string message_of(const diag::Status& s) { return s ? "" : s.error().message; }

TEST(LiveSession, BadSpecsAreRefusedWithTheParsersMessage) {
  SessionConfig c;
  c.input = "joystick";
  auto bad_input = Session::prepare(c);
  ASSERT_FALSE(bad_input);
  EXPECT_EQ(bad_input.error().id, diag::DiagId::BadOptionValue);
  EXPECT_NE(bad_input.error().message.find("joystick"), std::string::npos);
  c.input = "ndjson:-";
  c.arm = "bogus";
  auto bad_arm = Session::prepare(c);
  ASSERT_FALSE(bad_arm);
  EXPECT_EQ(bad_arm.error().message, "unknown arm 'bogus'; expected sim, ros, ros:ROBOT or none");
  c.arm = "sim";
  c.axis_map = "x,y";
  auto bad_axes = Session::prepare(c);
  ASSERT_FALSE(bad_axes);
  EXPECT_EQ(bad_axes.error().id, diag::DiagId::BadOptionValue);
  EXPECT_NE(bad_axes.error().message.find("'x,y' has 2 entries"), std::string::npos);
}

TEST(LiveSession, ARecordingMayNotOverwriteAnInput) {
  SessionConfig c;
  const std::string world =
      (testing::source_dir() / "examples/kitchen/kitchen.world.json").string();
  c.read_paths = {world};
  c.record = world;
  const diag::Status over_input = prepared(c)->check_recordings();
  ASSERT_FALSE(over_input);
  EXPECT_EQ(over_input.error().id, diag::DiagId::BadOptionValue);
  EXPECT_EQ(over_input.error().message, "--record '" + world + "' is the input '" + world +
                                            "'; recording over it would destroy it");
  c.record = "/tmp/a.trace.ndjson";
  EXPECT_EQ(message_of(prepared(c)->check_recordings()), "");
  c.record_bag = c.record;
  const diag::Status same = prepared(c)->check_recordings();
  ASSERT_FALSE(same);
  if (built_with_rosbag()) {
    EXPECT_NE(same.error().message.find("name the same file"), std::string::npos);
  } else {
    EXPECT_EQ(same.error().id, diag::DiagId::DeviceUnavailable);
  }
}

TEST(LiveSession, OpenNamesThePartThatFailedAndKeepsItsCode) {
  SessionConfig c;
  c.input = "replay:/nonexistent/x.trace.ndjson";
  const diag::Status no_input = prepared(c)->open();
  ASSERT_FALSE(no_input);
  EXPECT_EQ(no_input.error().id, diag::DiagId::FileUnavailable);
  EXPECT_EQ(no_input.error().message.rfind(
                "cannot open input 'replay:/nonexistent/x.trace.ndjson': /nonexistent/x", 0),
            0u)
      << no_input.error().message;
  c.input = "ndjson:-";
  c.inputs.stdin_fd = -1;  // never read: the recording fails first
  c.record = "/nonexistent-dir/run.trace.ndjson";
  const diag::Status no_recording = prepared(c)->open();
  ASSERT_FALSE(no_recording);
  EXPECT_EQ(no_recording.error().id, diag::DiagId::FileUnavailable);
  EXPECT_EQ(no_recording.error().message,
            "cannot write '/nonexistent-dir/run.trace.ndjson': No such file or directory");
}

TEST(LiveSession, TheKeyboardAndATerminalsStandardInputGetAHint) {
  SessionConfig c;
  EXPECT_EQ(prepared(c)->input_hint(false), "");
  EXPECT_NE(prepared(c)->input_hint(true).find("one JSON line each"), std::string::npos);
  c.input = "keyboard";
  EXPECT_NE(prepared(c)->input_hint(false).find("q quits"), std::string::npos);
}

TEST(LiveSession, HowARunEndedIsItsExitStatus) {
  auto s = prepared({});
  LoopReport r;
  r.reason = StopReason::kStopFlag;
  r.signal = 15;
  EXPECT_EQ(s->finish(r, false).status, 143);
  r.reason = StopReason::kInputLost;
  r.detail = "daemon gone";
  const RunEnd lost = s->finish(r, false);
  EXPECT_EQ(lost.status, 2);
  EXPECT_NE(lost.message.find("mdesc: error: input lost: daemon gone\n"), std::string::npos);
  r.reason = StopReason::kSinkFailed;
  EXPECT_EQ(s->finish(r, true).status, 0);  // a closed stdout ends a run quietly
  r.reason = StopReason::kInputEnded;
  r.detail = "";
  EXPECT_EQ(s->finish(r, false).status, 0);
}

TEST(LiveSession, AReplayOfAGoodTraceReadsThrough) {
  diag::DiagnosticEngine diags;
  const auto example = recognize::load_task(
      {(testing::source_dir() / "domains/kitchen.pddl").string(),
       (testing::source_dir() / "examples/kitchen/kitchen.world.json").string(),
       "",
       {},
       {}},
      diags);
  ASSERT_TRUE(example.ok());
  SessionConfig c;
  c.input =
      "replay:" + (testing::source_dir() / "examples/kitchen/pick-sponge.trace.ndjson").string();
  EXPECT_FALSE(prepared(c)->check_replay(*example.task, {}));
  c.input = "replay:/nonexistent.ndjson";  // left to open(), which names the input
  EXPECT_FALSE(prepared(c)->check_replay(*example.task, {}));
  c.input = "replay:" +
            (testing::source_dir() / "tests/cli/score-commit-not-applicable/trace.ndjson").string();
  EXPECT_TRUE(prepared(c)->check_replay(*example.task, {}));
}

/// A cycle at time t with a valid pose, the intention `action` at p.
CycleRecord cycle(double t, std::optional<std::string> action, double p) {
  CycleRecord c;
  c.input.t = t;
  c.pose_valid = true;
  c.intention.action = std::move(action);
  c.intention.p = p;
  return c;
}

/// A kitchen engine on the loop, and what CycleText shows of its cycles in `out`.
struct Shown {
  explicit Shown(CycleFormat format, CycleTextOptions options = {})
      : engine(k.engine()), adapter(engine, 0.01), text(format, adapter, std::move(options)) {}
  std::string printed() const { return std::string(out.data(), out.size()); }

  Kitchen k;
  recognize::Engine engine;
  RecognizerEngine adapter;
  CycleText text;
  fmt::memory_buffer out;
};

TEST(LiveCycleText, OffATerminalALineIsPrintedWhenTheIntentionChanges) {
  Shown s(CycleFormat::kText);
  s.text.format(cycle(0, std::nullopt, 0.4), s.out);
  s.text.format(cycle(0.01, std::nullopt, 0.5), s.out);  // unchanged: nothing
  s.text.format(cycle(0.02, "pick sponge1 table1 jaco", 0.9), s.out);
  EXPECT_EQ(s.printed(),
            "   0.000  uncertain  p 0.40\n   0.020  pick sponge1 table1 jaco  p 0.90\n");
  EXPECT_FALSE(s.text.raw());
  EXPECT_EQ(s.text.finish(), "");
}

TEST(LiveCycleText, OnATerminalOneLineIsRewrittenAndEndedAtTheEnd) {
  Shown s(CycleFormat::kText, {true, false, [](std::string_view name) {
                                 std::string marked(1, '[');
                                 marked.append(name).push_back(']');
                                 return marked;
                               }});
  s.text.format(cycle(0, "pick\x1b", 0.9), s.out);
  EXPECT_EQ(s.printed().rfind("\r   0.000  [pick\x1b]  p 0.90", 0), 0u) << s.printed();
  EXPECT_TRUE(s.text.raw());
  EXPECT_EQ(s.text.finish(), "\n");
  s.out.clear();
  s.text.format(cycle(0.01, "pick\x1b", 0.9), s.out);  // within 0.05 s of the last redraw
  EXPECT_EQ(s.out.size(), 0u);
}

TEST(LiveCycleText, NdjsonIsALinePerCycle) {
  Shown s(CycleFormat::kNdjson);
  s.text.format(cycle(0, std::nullopt, 0.4), s.out);
  s.text.format(cycle(0.01, std::nullopt, 0.4), s.out);
  const std::string lines = s.printed();
  EXPECT_EQ(std::count(lines.begin(), lines.end(), '\n'), 2);
  EXPECT_EQ(lines.front(), '{');
}

TEST(LiveCyclePrinter, PrintsTheTextAndTheWarningsAndAFailedStreamStopsTheLoop) {
  Shown s(CycleFormat::kText);
  std::ostringstream out, err;
  CyclePrinter printer(s.text, out, err);
  CycleRecord c = cycle(0, std::nullopt, 0.4);
  const std::vector<std::string> notices{"stdin:3: not JSON"};
  c.notices = notices;
  EXPECT_TRUE(printer.on_cycle(c));
  EXPECT_EQ(out.str(), "   0.000  uncertain  p 0.40\n");
  EXPECT_EQ(err.str(), "mdesc: warning: stdin:3: not JSON\n");
  out.setstate(std::ios::badbit);
  EXPECT_FALSE(printer.on_cycle(cycle(0.01, "pick sponge1 table1 jaco", 0.9)));
  EXPECT_TRUE(printer.broken_pipe());
}

TEST(LiveCyclePrinter, TerminalTextGoesToTheRawStreamAndEndsWithANewline) {
  Shown s(CycleFormat::kText, {true, false, {}});
  std::ostringstream out, err, raw;
  CyclePrinter printer(s.text, out, err, &raw);
  EXPECT_TRUE(printer.on_cycle(cycle(0, "pick sponge1 table1 jaco", 0.9)));
  EXPECT_EQ(out.str(), "");
  EXPECT_EQ(raw.str().rfind("\r   0.000  pick sponge1 table1 jaco  p 0.90", 0), 0u) << raw.str();
  printer.finish();
  EXPECT_EQ(out.str(), "\n");
}

}  // namespace
}  // namespace mdesc::live
