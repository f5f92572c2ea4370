#pragma once
// The moment `mdesc explain` explains: an engine in a state and the sample it last folded in,
// either from a recorded trace (run up to its first sample at or after a time) or from a
// command given as numbers (one sample in the world's initial state).
//
// Example:
// ```
// recognize::Engine engine(task, model, {});
// recognize::TraceMoment m = recognize::moment_from_trace(engine, "run1.trace.ndjson", 2.5, {});
// if (m.sample) print(*recognize::explain(engine, sm, *m.sample, "place sponge1 table1 jaco"));
// ```

#include <Eigen/Core>
#include <optional>
#include <string>

#include "mdesc/diag/expected.hpp"
#include "mdesc/recognize/engine.hpp"
#include "mdesc/recognize/replay.hpp"
#include "mdesc/world/world.hpp"

namespace mdesc::recognize {

/// The engine's moment in a trace: `sample`, or the failure that says why there is none. When
/// the trace cannot be replayed up to there, `replay_error` locates that in the trace (render
/// it with render_replay_error; `sample` holds its message); else the trace ends before the
/// time (MD0900 BadOptionValue: the --at value).
struct TraceMoment {
  diag::Expected<Sample> sample;
  std::optional<ReplayError> replay_error = std::nullopt;
};

/// Replays `path` into `engine` up to its first sample at or after `at` (s, finite), which is
/// left folded in; the engine keeps the state there.
TraceMoment moment_from_trace(Engine& engine, const std::string& path, double at,
                              const ReplayOptions& options);

/// A command at a position: each part unset takes its default (the world's manipulator, zero
/// velocities).
struct Command {
  std::optional<Eigen::Vector3d> position, linear, angular;
};

/// Steps `engine` once with `command` (dt 0.01 s) in `world`, into `sample`; false, with the
/// engine untouched, when a value is not finite.
bool moment_from_command(Engine& engine, const world::World& world, const Command& command,
                         Sample& sample);

}  // namespace mdesc::recognize
