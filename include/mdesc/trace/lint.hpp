#pragma once
// A trace checked whole, as `mdesc lint DOMAIN WORLD TRACE` checks it: every line the reader
// rejects (objects the world lacks among them), hand positions far outside the arm's reach
// (once, with their count) and an implausible median sample period, all as diagnostics.
//
// Example:
// ```
// source::FileId f = sm.read_file("run1.trace.ndjson").file;
// if (trace::is_trace("run1.trace.ndjson", sm.text(f))) trace::lint_trace(sm, f, path, &w, engine);
// ```

#include <string_view>

#include "mdesc/diag/diagnostic.hpp"
#include "mdesc/source/source.hpp"
#include "mdesc/trace/reader.hpp"
#include "mdesc/world/world.hpp"

namespace mdesc::trace {

/// The plausible median sample period of a trace (s): a teleoperation recording is sampled
/// at 1 kHz to 1 Hz; outside that the times are likely in another unit.
inline constexpr double kMinPlausiblePeriod = 1e-3;
inline constexpr double kMaxPlausiblePeriod = 1.0;

/// Whether `path` ends with `suffix` (lower case), in any case.
bool has_extension(std::string_view path, std::string_view suffix);

/// A trace by its name (.ndjson, .jsonl, .csv) or, for any name, by an NDJSON header line.
bool is_trace(std::string_view path, std::string_view text);

/// Checks "objects" entries of a trace against the world's objects and attributes; `w` must
/// outlive the resolver.
AttributeResolver resolver_for_world(const world::World& w);

/// Reports the problems of the trace `file` (named `path`, whose extension gives its format)
/// to `engine`. `w` is the world it is checked against, if any: without one, objects are not
/// checked and the reach is the default one.
void lint_trace(const source::SourceManager& sm, source::FileId file, std::string_view path,
                const world::World* w, diag::DiagnosticEngine& engine);

}  // namespace mdesc::trace
