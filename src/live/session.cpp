#include "mdesc/live/session.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <fstream>

#include "mdesc/live/cycle_json.hpp"
#include "mdesc/live/record.hpp"

namespace mdesc::live {
namespace {

/// The exit status of a finished loop, with what ended it said into `message`.
int exit_status(const LoopReport& report, bool bag_closed, bool broken_pipe, std::string& message) {
  switch (report.reason) {
    case StopReason::kStopFlag:
      // 128 + the signal's number, as a shell reports a process the signal ended (SIGINT: 130).
      return report.signal > 0 ? 128 + report.signal : 130;
    case StopReason::kInputLost:
      message += "mdesc: error: input lost: " + report.detail + '\n';
      return 2;
    case StopReason::kDuration:
    case StopReason::kInputEnded:
      if (report.reason == StopReason::kInputEnded && !report.detail.empty())
        message += "mdesc live: input ended: " + report.detail + '\n';
      return bag_closed ? 0 : 2;
    case StopReason::kSinkFailed:
      if (broken_pipe) return 0;
      message += "mdesc: error: " + report.detail + '\n';
      return 2;
    case StopReason::kException:
      message += "mdesc: error: " + report.detail + '\n';
      return 2;
  }
  return 0;
}

/// `failure`, its message put after `context`: "cannot open arm 'ros': no ROS master ...".
diag::Diagnostic within(const std::string& context, diag::Diagnostic failure) {
  failure.message = context + ": " + failure.message;
  return failure;
}

}  // namespace

Session::~Session() = default;

diag::Expected<std::unique_ptr<Session>> Session::prepare(SessionConfig config) {
  auto in = parse_input_spec(config.input);
  if (!in) return std::move(in).error();
  auto a = parse_arm_spec(config.arm);
  if (!a) return std::move(a).error();
  auto axes = parse_axis_map(config.axis_map);
  if (!axes) return std::move(axes).error();
  std::unique_ptr<Session> s(new Session(std::move(config)));
  s->input_spec_ = *in;
  s->arm_spec_ = *a;
  s->c_.inputs.spacenav.axes = *axes;
  return s;
}

std::optional<recognize::ReplayError> Session::check_replay(
    const recognize::LoadedTask& task, const recognize::EngineOptions& options) const {
  std::error_code regular_ec;
  if (input_spec_.kind != InputSpec::Kind::kReplay ||
      !std::filesystem::is_regular_file(input_spec_.argument, regular_ec) ||
      !std::ifstream(input_spec_.argument).good())
    return std::nullopt;
  recognize::Engine dry(*task.task, *task.model, options);
  recognize::TraceListener quiet;
  recognize::ReplayOptions ro;
  ro.max_gap = options.max_gap;
  return recognize::replay_trace(dry, input_spec_.argument, ro, quiet).error;
}

diag::Status Session::check_recordings() const {
  if (!c_.record_bag.empty() && !built_with_rosbag())
    return diag::failure(diag::DiagId::DeviceUnavailable,
                         "--record-bag needs a build with ROS 1 (Debian: librosbag-storage-dev "
                         "and the ROS packages of scripts/deps.sh test); this mdesc was built "
                         "without it");
  std::vector<std::string> read_paths = c_.read_paths;
  if (input_spec_.kind == InputSpec::Kind::kReplay) read_paths.push_back(input_spec_.argument);
  for (const auto& [option, path] :
       {std::pair{"--record", c_.record}, std::pair{"--record-bag", c_.record_bag}}) {
    if (path.empty()) continue;
    if (const auto same = same_file_as(path, read_paths))
      return diag::failure(
          diag::DiagId::BadOptionValue,
          fmt::format("{} '{}' is the input '{}'; recording over it would destroy it", option, path,
                      *same));
  }
  if (!c_.record.empty() && c_.record == c_.record_bag)
    return diag::failure(
        diag::DiagId::BadOptionValue,
        fmt::format("--record and --record-bag name the same file '{}'", c_.record));
  return {};
}

diag::Status Session::open() {
  if (auto checked = check_recordings(); !checked) return checked;
  auto arm = open_arm(arm_spec_, c_.arms);
  if (!arm) return within(fmt::format("cannot open arm '{}'", c_.arm), std::move(arm).error());
  arm_ = std::move(*arm);
  auto input = open_input(input_spec_, c_.inputs);
  if (!input) {
    arm_->stop();
    return within(fmt::format("cannot open input '{}'", c_.input), std::move(input).error());
  }
  input_ = std::move(*input);
  diag::Status recording = open_recordings();
  if (!recording) arm_->stop();
  return recording;
}

diag::Status Session::open_recordings() {
  if (!c_.record.empty()) {
    auto file = open_recording(c_.record);
    if (!file) return std::move(file).error();
    record_.reset(*file);
  }
  if (!c_.record_bag.empty()) {
    BagOptions bag_options;
    bag_options.robot = arm_spec_.robot.empty() ? c_.arms.ros.robot : arm_spec_.robot;
    auto bag = BagRecorder::open(c_.record_bag, bag_options);
    if (!bag)
      return within(fmt::format("--record-bag: cannot write '{}'", c_.record_bag),
                    std::move(bag).error());
    bag_ = std::move(*bag);
  }
  return {};
}

std::string Session::input_hint(bool stdin_is_tty) const {
  if (input_spec_.kind == InputSpec::Kind::kKeyboard)
    return "mdesc live: keys: w/s a/d r/f move x y z, i/k j/l u/o turn, space stops, g grasp, "
           "h release, q quits\n";
  if (input_spec_.kind == InputSpec::Kind::kNdjson && stdin_is_tty)
    return "mdesc live: reading commands from standard input, one JSON line each, e.g. "
           "{\"linear\":[0.05,0,0]} or {\"event\":\"grasp\"}; ^C stops\n";
  return {};
}

std::string Session::describe(const RecognizerEngine& engine) const {
  return fmt::format("mdesc live: {} -> {} at {:g} Hz, {} feasible actions\n", input_->describe(),
                     arm_->describe(), c_.loop.rate_hz, engine.feasible());
}

LoopReport Session::run(RecognizerEngine& engine, CycleSink& printer,
                        const std::atomic<int>& stop) {
  // A lost input never comes back (a read error, a dead daemon, a replay that broke): the arm
  // is stopped and the run ends with exit 2 instead of commanding zero until ^C.
  c_.loop.stop_when_input_lost = true;
  const double period = 1.0 / c_.loop.rate_hz;
  std::optional<RecognizerRecorder> recorder;
  std::optional<BagCycleSink> bag_recorder;
  std::vector<CycleSink*> sinks{&printer};
  if (record_) {
    recorder.emplace(record_.get(), TraceHeader{period, c_.world_name}, c_.record);
    sinks.push_back(&*recorder);
  }
  if (bag_) {
    bag_recorder.emplace(*bag_, engine, c_.record_bag);
    sinks.push_back(&*bag_recorder);
  }
  LoopReport report = run_loop(*input_, *arm_, engine, sinks, c_.loop, stop);
  arm_.reset();  // stopped by run_loop; a ROS node goes down here
  return report;
}

RunEnd Session::finish(const LoopReport& report, bool broken_pipe) {
  RunEnd end;
  if (c_.loop.realtime && !report.realtime_granted)
    end.message +=
        "mdesc live: warning: --realtime: SCHED_FIFO was not granted (needs "
        "CAP_SYS_NICE or an rtprio limit); ran with the normal scheduler\n";
  end.message += report_text(report, c_.loop.rate_hz);
  const diag::Status closed = bag_ ? bag_->close() : diag::Status();
  const bool bag_closed = closed || report.reason == StopReason::kSinkFailed;
  if (!bag_closed)
    end.message +=
        fmt::format("mdesc: error: closing '{}': {}\n", c_.record_bag, closed.error().message);
  end.status = exit_status(report, bag_closed, broken_pipe, end.message);
  return end;
}

}  // namespace mdesc::live
