#pragma once
// One run of `mdesc live` put together: the input and the arm from their specs, the
// recordings (a trace, a ROS bag), the loop over them with a recognition engine, and how the
// run ended as an exit status and a message. Every step that can fail returns a
// diag::Expected or diag::Status for the caller to print; nothing here prints.
//
// Example:
// ```
// live::SessionConfig c;
// c.input = "replay:run1.trace.ndjson";
// auto prepared = live::Session::prepare(c);
// if (!prepared) return fail(prepared.error());
// live::Session& s = **prepared;
// if (auto ok = s.open(); !ok) return fail(ok.error());
// live::LoopReport r = s.run(adapter, printer, stop);
// live::RunEnd end = s.finish(r, printer_broken_pipe);
// ```

#include <atomic>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "mdesc/live/arm.hpp"
#include "mdesc/live/bag.hpp"
#include "mdesc/live/input.hpp"
#include "mdesc/live/loop.hpp"
#include "mdesc/live/recognizer_engine.hpp"
#include "mdesc/recognize/load.hpp"
#include "mdesc/recognize/replay.hpp"

namespace mdesc::live {

/// What a run is asked for, as the command line says it.
struct SessionConfig {
  std::string input = "ndjson:-";
  std::string arm = "sim";
  std::string axis_map = "z,-x,y,rz,-rx,ry";
  std::string record;      ///< trace file written every cycle; empty: none
  std::string record_bag;  ///< ROS 1 bag written every cycle (builds with ROS); empty: none
  /// The files the run reads (domain, world, geometry): a recording over one would destroy it.
  std::vector<std::string> read_paths;
  std::string world_name;  ///< the world named in the recorded trace's header
  LoopOptions loop;
  InputOptions inputs;
  ArmOptions arms;
};

/// How a run ended: the process's exit status (0 when the input or the duration ended, 2 on
/// an input error, 128 + N after signal N) and what to say on stderr (empty: nothing).
struct RunEnd {
  int status = 0;
  std::string message;
};

class Session {
 public:
  /// Parses --input, --arm and --axis-map; fails (MD0900) when one is wrong.
  static diag::Expected<std::unique_ptr<Session>> prepare(SessionConfig config);
  ~Session();

  const SessionConfig& config() const { return c_; }
  /// For what is known only once the task is loaded (the sim arm's start pose).
  SessionConfig& config() { return c_; }
  const InputSpec& input_spec() const { return input_spec_; }

  /// A replay input is read through once before the arm moves, by the replay of `score`: a
  /// commit that is not applicable, or an object the world lacks, is an error naming its line.
  /// Only a regular file that opens is read: anything else is left to open(), which names the
  /// input and never blocks on a FIFO.
  /// The engine it is read by is made from `task` with `options`, apart from the run's.
  std::optional<recognize::ReplayError> check_replay(const recognize::LoadedTask& task,
                                                     const recognize::EngineOptions& options) const;

  /// The recordings can be written: the build has rosbag for a bag (else MD0903), and neither
  /// names a file the run reads or the other (else MD0900).
  diag::Status check_recordings() const;

  /// Checks the recordings (check_recordings), then opens the arm, the input, then the
  /// recordings (created or truncated only once the arm and the input are open: a typo in
  /// --input leaves the last recording as it was). On failure (as open_arm, open_input,
  /// open_recording and BagRecorder::open say, the message naming the part) the arm is stopped.
  diag::Status open();

  /// What the operator may need to know before the first cycle (the keys of the keyboard, the
  /// line format on a terminal's standard input); empty when nothing.
  std::string input_hint(bool stdin_is_tty) const;

  /// "INPUT -> ARM at R Hz, N feasible actions" for the start of the run.
  std::string describe(const RecognizerEngine& engine) const;

  /// Runs the loop until the input, the duration or `stop` ends it: `printer` gets every
  /// cycle first, then the recordings. A lost input ends the run (it never comes back). The
  /// arm is stopped and closed when it returns.
  LoopReport run(RecognizerEngine& engine, CycleSink& printer, const std::atomic<int>& stop);

  /// Closes the bag (its index is written last: until then a kill leaves a bag that `rosbag
  /// reindex` repairs) and says how the run ended: the message holds, in order, a warning when
  /// --realtime was not granted, the loop's statistics, an error closing the bag and why the
  /// run stopped. `broken_pipe`: the printer stopped the loop because standard output closed,
  /// which ends a run quietly.
  RunEnd finish(const LoopReport& report, bool broken_pipe);

 private:
  explicit Session(SessionConfig config) : c_(std::move(config)) {}
  diag::Status open_recordings();

  struct FileCloser {
    void operator()(std::FILE* f) const { std::fclose(f); }
  };
  SessionConfig c_;
  InputSpec input_spec_;
  ArmSpec arm_spec_;
  // Closed in the reverse order: the recordings, the input, the arm.
  std::unique_ptr<Arm> arm_;
  std::unique_ptr<Input> input_;
  std::unique_ptr<std::FILE, FileCloser> record_;
  std::unique_ptr<BagRecorder> bag_;
};

}  // namespace mdesc::live
