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
#include <vector>

#include "mdesc/diag/expected.hpp"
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
  std::string error() const override {
    return writer_.status() ? std::string() : writer_.status().error().message;
  }

  /// Samples written so far.
  std::uint64_t samples() const { return samples_; }

 private:
  trace::TraceWriter writer_;
  std::uint64_t samples_ = 0;
};

/// The recording of a run with RecognizerEngine: the TraceRecorder minus commit lines that an
/// event line already implies (`score` commits the intention on a recorded grasp or release,
/// so writing the commit too would commit it twice); its error names the file.
class RecognizerRecorder final : public CycleSink {
 public:
  RecognizerRecorder(std::FILE* file, const TraceHeader& header, std::string path)
      : rec_(file, header), path_(std::move(path)) {}
  bool on_cycle(const CycleRecord& cycle) override;
  std::string error() const override;

 private:
  TraceRecorder rec_;
  std::string path_;
};

/// Opens a recording for writing (created or truncated). Non-blocking, so that a FIFO without
/// a reader is an error (ENXIO) rather than a loop that never starts. Fails with MD0901
/// ("cannot write 'PATH': why"); the caller closes the file it gets.
diag::Expected<std::FILE*> open_recording(const std::string& path);

/// The first of `paths` that is the same file (device and inode) as `path`, if any; none
/// when `path` does not exist yet. Empty paths and "-" are passed over.
std::optional<std::string> same_file_as(const std::string& path,
                                        const std::vector<std::string>& paths);

/// Formats a trace sample line (no newline) exactly as the recorder writes it.
std::string format_trace_sample(const CycleInput& sample);

}  // namespace mdesc::live
