#pragma once
// Traces that name their world: score, eval and fit may leave WORLD out when every trace's
// header says which world it was recorded in ({"mdesc_trace":1,"world":"x.world.json"}).

#include <optional>
#include <string>
#include <string_view>

namespace mdesc::trace {

/// The world a trace's header names, as a path to open: a relative one is taken relative to
/// the trace's folder, as the recorder wrote it. Nullopt when the trace cannot be opened, has
/// no header (CSV) or its header names no world. Reads the first record only.
std::optional<std::string> header_world(const std::string& trace_path);

/// Whether `path` is named like a trace (*.ndjson, *.jsonl, *.csv) rather than like a world
/// (*.world.json, *.pddl): the second argument of score, eval and fit may be either.
bool named_like_trace(std::string_view path);

}  // namespace mdesc::trace
