#pragma once
// The recognizer of `score` behind the loop's IntentionEngine interface: each cycle a trace
// sample in the world frame W, taken to be the robot base frame B (frames.hpp).
//
// Example:
//   recognize::Engine engine(task, model, options);
//   live::RecognizerEngine adapter(engine, 1.0 / rate_hz);
//   live::run_loop(input, arm, adapter, sinks, loop_options, stop);

#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "mdesc/live/loop.hpp"
#include "mdesc/recognize/engine.hpp"
#include "mdesc/recognize/replay.hpp"
#include "mdesc/trace/record.hpp"

namespace mdesc::live {

/// What one operator event did to the engine in a cycle.
struct EventOutcome {
  OperatorEvent event = OperatorEvent::kGrasp;
  std::optional<std::string> commit;  ///< committed action; empty: intention was uncertain
  std::size_t feasible_after = 0;
};

/// Each cycle is one sample in W, applied through the trace replay of `score`
/// (recognize::Replay): objects, the sample, events (grasp and release commit what the operator
/// was doing), then explicit commits. The intention is the one after the sample, before what the
/// events commit (as `score` prints it).
class RecognizerEngine final : public IntentionEngine, private recognize::TraceListener {
 public:
  /// `period` (s) is the dt of the first cycle; later ones use the time since the previous one.
  RecognizerEngine(recognize::Engine& engine, double period);

  Intention step(const CycleInput& in) override;

  /// The events of the cycle just stepped and what they committed.
  const std::vector<EventOutcome>& outcomes() const { return outcomes_; }
  /// The events of cycle `c` and what they did: none when the engine did not step (no pose).
  const std::vector<EventOutcome>& outcomes(const CycleRecord& c) const;
  /// The explicit commits of the cycle just stepped: what each committed, feasible after.
  const std::vector<std::pair<std::string, std::size_t>>& commits() const { return commits_; }
  /// Problems of the cycle just stepped (an unknown object, a commit that is not applicable),
  /// each "t = 1.230 s: ...".
  const std::vector<std::string>& errors() const { return errors_; }
  /// How many actions are feasible now.
  std::size_t feasible() const { return engine_.feasible().size(); }

 private:
  void apply(const trace::TraceRecord& r);
  void on_sample(const recognize::Engine& e, const trace::TraceRecord&) override;
  void on_commit(const recognize::Engine& e, const trace::TraceRecord&,
                 const std::optional<trace::EventKind>& event,
                 const std::optional<recognize::CommitResult>& commit) override;

  recognize::Engine& engine_;
  double period_;
  recognize::Replay replay_;
  std::optional<double> last_t_;
  Intention* out_ = nullptr;
  std::vector<EventOutcome> outcomes_;
  std::vector<std::pair<std::string, std::size_t>> commits_;
  std::vector<std::string> errors_;
};

}  // namespace mdesc::live
