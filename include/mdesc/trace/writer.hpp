#pragma once
// Writes traces as NDJSON, exactly in the form the reader reads (docs/formats.md), one record per
// line, each line flushed at once so that a killed process loses at most the line being
// written (live --record, simulate).
//
// Example:
// ```
// trace::TraceWriter w(stdout);
// w.write_header({.world = "kitchen.world.json", .period = 0.01});
// trace::TraceRecord r;
// r.t = 0.0; r.has_sample = true; r.position_W = {0.2, 0, 0.4}; r.linear_W = {0, 0.05, -0.08};
// if (!w.write(r)) fail(w.status().error());   // MD0901: the output failed
// ```

#include <cstdio>
#include <ostream>
#include <string>

#include "mdesc/diag/expected.hpp"
#include "mdesc/trace/record.hpp"

namespace mdesc::trace {

/// The NDJSON text of a header / record, without the newline. Numbers are written in the
/// shortest form that reads back to the same double; -0 is written as 0. Non-finite numbers
/// (which a valid record never holds) are written as null, so the reader rejects them.
std::string format_header(const TraceHeader& h);
std::string format_record(const TraceRecord& r);

class TraceWriter {
 public:
  /// Writes to `file` (not owned, not closed).
  explicit TraceWriter(std::FILE* file) : file_(file) {}
  /// Writes to `out` (not owned).
  explicit TraceWriter(std::ostream& out) : out_(&out) {}

  bool write_header(const TraceHeader& h);
  /// One line; false (and status() failed) when the output fails. Keeps failing after that.
  bool write(const TraceRecord& r);
  /// Success, or the first failure of the output (MD0901, "cannot write the trace: ...").
  const diag::Status& status() const { return status_; }
  std::uint64_t lines() const { return lines_; }

 private:
  bool emit();
  std::FILE* file_ = nullptr;
  std::ostream* out_ = nullptr;
  std::string line_;
  diag::Status status_;
  std::uint64_t lines_ = 0;
};

}  // namespace mdesc::trace
