#pragma once
// A simulation spec as `mdesc simulate` gives it, from text: the grounded actions with their
// approach styles, and the world as the written trace's header names it; and the simulated
// trace as the NDJSON text it writes.
//
// Example:
// ```
// eval::SimulationSpec spec;
// if (auto added = eval::add_actions(spec, task, {"pick cup1 table1 jaco"}, {"above"}); !added)
//   fail(added.error());
// spec.world_name = eval::header_world_name("kitchen.world.json", "out/cup.trace.ndjson");
// if (auto sim = eval::simulate(task, model, world, spec)) std::cout << eval::trace_text(*sim);
// ```

#include <string>
#include <vector>

#include "mdesc/eval/simulate.hpp"
#include "mdesc/ground/task.hpp"

namespace mdesc::eval {

/// Parses `actions` ("pick cup1 table1 jaco") into spec.actions, in order; the k-th of
/// `styles` ("auto", "above", "side") is the k-th action's approach, auto when missing or not
/// a style. MD0900 (BadOptionValue) naming the action that does not parse.
diag::Status add_actions(SimulationSpec& spec, const ground::Task& task,
                         const std::vector<std::string>& actions,
                         const std::vector<std::string>& styles);

/// The world as the header of a trace written to `trace_path` names it, so that
/// `mdesc score DOMAIN TRACE` finds it: relative to the trace's directory, or as given when
/// the trace goes to standard output (`trace_path` empty or "-") or a path cannot be made
/// absolute.
std::string header_world_name(const std::string& world_path, const std::string& trace_path);

/// The trace as NDJSON: its header line, then a line per record.
std::string trace_text(const Simulation& sim);

}  // namespace mdesc::eval
