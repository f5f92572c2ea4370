// The live loop as a process, for the end-to-end tests (signals, ROS nodes that must be
// separate processes): the library's parts with a trivial engine. Not the `mdesc live` CLI,
// which runs the real recognizer.
//
//   mdesc_live_harness --input SPEC --arm SPEC [--rate HZ] [--duration S] [--record FILE]
//                      [--input-timeout S] [--arm-timeout S] [--connect-timeout S] [--realtime]
// Prints the loop report as JSON on stdout; input notices and faults on stderr. Exit 130 after a
// signal (once the arm is stopped), 2 when a part cannot be opened, 0 otherwise.
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>

#include "mdesc/live/loop.hpp"
#include "mdesc/live/record.hpp"
#include "mdesc/live/signal.hpp"

namespace {

using namespace mdesc::live;

/// Names "move" while moving; commits on grasp.
class PassthroughEngine : public IntentionEngine {
 public:
  Intention step(const CycleInput& in) override {
    Intention out;
    if (!in.velocity.is_zero()) out.action = "move";
    for (const auto e : in.events) {
      if (e == OperatorEvent::kGrasp) out.commit = "move";
    }
    return out;
  }
};

/// Reports fault changes and input notices on stderr (the CLI's job in `mdesc live`).
class StderrSink : public CycleSink {
 public:
  bool on_cycle(const CycleRecord& c) override {
    for (const auto& n : c.notices) std::fprintf(stderr, "notice: %s\n", n.c_str());
    if (c.faults.bits() != last_) {
      std::string names;
      for (std::size_t f = 0; f < kFaultCount; ++f) {
        if (c.faults.has(static_cast<Fault>(f))) {
          names +=
              std::string(names.empty() ? "" : ",") + std::string(to_string(static_cast<Fault>(f)));
        }
      }
      std::fprintf(stderr, "faults t=%.3f: %s\n", c.input.t,
                   names.empty() ? "none" : names.c_str());
      last_ = c.faults.bits();
    }
    return true;
  }

 private:
  std::uint8_t last_ = 0xff;
};

}  // namespace

int main(int argc, char** argv) {
  std::string input_text = "ndjson:-", arm_text = "sim", record;
  LoopOptions loop;
  InputOptions input_options;
  ArmOptions arm_options;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool has_value = i + 1 < argc;
    if (a == "--input" && has_value) {
      input_text = argv[++i];
    } else if (a == "--arm" && has_value) {
      arm_text = argv[++i];
    } else if (a == "--rate" && has_value) {
      loop.rate_hz = std::atof(argv[++i]);
    } else if (a == "--duration" && has_value) {
      loop.duration = std::atof(argv[++i]);
    } else if (a == "--record" && has_value) {
      record = argv[++i];
    } else if (a == "--input-timeout" && has_value) {
      loop.safety.input_timeout = std::atof(argv[++i]);
    } else if (a == "--arm-timeout" && has_value) {
      loop.safety.arm_timeout = std::atof(argv[++i]);
    } else if (a == "--realtime") {
      loop.realtime = true;
    } else if (a == "--connect-timeout" && has_value) {
      arm_options.ros.connect_timeout = std::atof(argv[++i]);
    } else {
      std::fprintf(stderr, "mdesc_live_harness: bad argument '%s'\n", a.c_str());
      return 2;
    }
  }
  const auto fail = [](const mdesc::diag::Diagnostic& failure) {
    std::fprintf(stderr, "error: %s\n", failure.message.c_str());
    return 2;
  };
  const auto input_spec = parse_input_spec(input_text);
  if (!input_spec) return fail(input_spec.error());
  const auto arm_spec = parse_arm_spec(arm_text);
  if (!arm_spec) return fail(arm_spec.error());
  SignalStop signals;  // before the parts: a ^C during a slow connect still stops cleanly
  auto opened_arm = open_arm(*arm_spec, arm_options);
  if (!opened_arm) return fail(opened_arm.error());
  std::unique_ptr<Arm>& arm = *opened_arm;
  auto opened_input = open_input(*input_spec, input_options);
  if (!opened_input) return fail(opened_input.error());
  Input& input = **opened_input;
  std::FILE* rec_file = nullptr;
  std::unique_ptr<TraceRecorder> recorder;
  if (!record.empty()) {
    rec_file = std::fopen(record.c_str(), "w");
    if (!rec_file) {
      std::perror(record.c_str());
      return 2;
    }
    recorder = std::make_unique<TraceRecorder>(rec_file, TraceHeader{1.0 / loop.rate_hz, {}});
  }
  PassthroughEngine engine;
  StderrSink log;
  std::vector<CycleSink*> sinks{&log};
  if (recorder) sinks.push_back(recorder.get());
  std::fprintf(stderr, "running: %s -> %s\n", input.describe().c_str(), arm->describe().c_str());
  const LoopReport report = run_loop(input, *arm, engine, sinks, loop, signals.flag());
  arm.reset();  // stopped by run_loop; the ROS node goes down here
  if (rec_file) std::fclose(rec_file);
  std::cout << to_json(report).dump() << std::endl;
  if (report.reason == StopReason::kStopFlag) return 130;
  return report.reason == StopReason::kException || report.reason == StopReason::kSinkFailed ? 1
                                                                                             : 0;
}
