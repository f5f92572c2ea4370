#pragma once
// Records every cycle as NDJSON trace lines (docs/formats.md, written by trace::TraceWriter): a
// header, then per cycle one sample
// {"t","position","linear","angular","orientation"}, one {"t","event"} line per operator event
// and a {"t","commit"} line when the engine commits. Each cycle is flushed to the kernel, so
// killing the process loses at most the cycle being written. `score` and `eval` read the file
// as any other trace.

#include <cstdio>
#include <optional>
#include <string>

#include "mdesc/live/loop.hpp"
#include "mdesc/trace/writer.hpp"

namespace mdesc::live {

struct TraceHeader {
  double period = 0.01;              ///< s, the loop period
  std::optional<std::string> world;  ///< world file name, when known
};

class TraceRecorder : public CycleSink {
 public:
  /// Writes to `file` (not owned, not closed); the header is written at once.
  TraceRecorder(std::FILE* file, const TraceHeader& header);

  bool on_cycle(const CycleRecord& cycle) override;
  std::string error() const override { return writer_.error(); }

  /// Samples written so far.
  std::uint64_t samples() const { return samples_; }

 private:
  trace::TraceWriter writer_;
  std::uint64_t samples_ = 0;
};

/// Formats a trace sample line (no newline) exactly as the recorder writes it.
std::string format_trace_sample(const CycleInput& sample);

}  // namespace mdesc::live
