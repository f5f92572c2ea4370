#pragma once
// Streaming trace readers (docs/formats.md): NDJSON (`*.trace.ndjson`, `*.jsonl`) and CSV
// (`*.trace.csv`). A pull API, one record per call, in memory bounded by the longest line
// (max_line_bytes) whatever the trace's length. Validation is strict and every problem is a
// TraceProblem value with its line (and column or field); nothing is printed.
//
// Example:
// ```
// auto opened = trace::open_trace("run1.trace.ndjson", {});
// if (!opened.reader) { report(opened.error); return; }
// trace::TraceRecord r;
// for (;;) {
//   auto status = opened.reader->next(r);
//   if (status == trace::ReadStatus::kEnd) break;
//   if (status == trace::ReadStatus::kError) { report(opened.reader->error()); break; }
//   if (r.gap) restart_belief();
//   if (r.has_sample) score(r);
// }
// ```
//
// Choices (documented in mdesc-trace(5) terms):
// - Unknown keys (NDJSON) and unknown columns (CSV) are errors by default, naming the closest
//   known one: a misspelt "lable" would otherwise silently drop the ground truth.
//   `unknown_keys = kIgnore` accepts them (for traces written by newer tools).
// - Blank lines are skipped. A header is only valid as the first non-blank line.
// - Equal timestamps are allowed (an event at the time of its sample); decreasing ones are not.
// - CSV: a `label` cell `null` means "no action intended" (JSON null); an empty cell means no
//   change. Cells may be quoted ("a, b" with "" for a quote). Vector columns (x y z, vx vy vz,
//   wx wy wz, qx qy qz qw) are all present or all empty in a row.
// - orientation must be a unit quaternion to 1e-3 (it is then normalised); zero is an error.
// - After an error the reader can go on with the next line (next() again), so a validator can
//   list every bad line; time order is checked against the last good record.

#include <cstdint>
#include <functional>
#include <istream>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "mdesc/descriptor/motion_table.hpp"
#include "mdesc/diag/diagnostic.hpp"
#include "mdesc/diag/expected.hpp"
#include "mdesc/trace/record.hpp"

namespace mdesc::trace {

enum class TraceFormat : std::uint8_t { kNdjson, kCsv };
std::string_view format_name(TraceFormat f);  ///< "ndjson", "csv"

/// By extension: .ndjson / .jsonl / .json -> NDJSON, .csv -> CSV; nullopt otherwise (and for
/// "-", standard input).
std::optional<TraceFormat> format_from_extension(std::string_view path);
/// By content: the first non-blank byte '{' means NDJSON, anything else CSV.
TraceFormat format_from_content(std::string_view first_bytes);

/// What went wrong, for mapping onto diagnostic codes.
enum class TraceErrorKind : std::uint8_t {
  kIo,              ///< the file cannot be opened or read
  kLineTooLong,     ///< a line longer than max_line_bytes
  kBadJson,         ///< not valid JSON, or not a JSON object
  kBadHeader,       ///< header version, fields, or a header that is not the first line
  kUnknownKey,      ///< an NDJSON key or CSV column the format does not have
  kMissingField,    ///< a required field or column is absent ("t", "linear", CSV "vx" ...)
  kBadValue,        ///< wrong type, non-numeric, non-finite, wrong vector length, bad quaternion
  kEmptyRecord,     ///< a line with a time but nothing else
  kDecreasingTime,  ///< t smaller than the previous record's
  kCsvHeader,       ///< CSV header: duplicate column, required column missing
  kCellCount,       ///< CSV row with more or fewer cells than the header
  kUnknownObject,   ///< "objects": an object or attribute the world does not have
  kBadAttribute,    ///< "objects": an attribute value that parse_attribute_json rejects
};

/// A trace problem (MD07xx), in terms of lines: a line the reader rejects, or a record the
/// replay cannot apply. trace::report (diagnose.hpp) makes it a diagnostic at its line.
struct TraceProblem {
  diag::DiagId id = diag::DiagId::TraceBadRecord;
  std::size_t line = 0;    ///< 1-based; 0 = about the whole trace (it cannot be opened)
  std::size_t column = 0;  ///< 1-based byte column of the offending key/cell; 0 = the whole line
  std::string message;     ///< plain words, without the location
  /// What went wrong, in the reader's terms (kIo also for a problem that is not the reader's).
  TraceErrorKind kind = TraceErrorKind::kIo;
  std::string field = {};  ///< key, column name or JSON pointer ("/objects/cup1/axis")
  /// The offending line's text (without its terminator; empty when not about a line): a
  /// streamed trace is not kept, so this is what a diagnostic shows under its caret.
  std::string text = {};
};

/// "LINE:COLUMN: MESSAGE" style text for a TraceProblem, prefixed with `file` when given.
std::string to_string(const TraceProblem& e, std::string_view file = {});

enum class UnknownKeys : std::uint8_t { kError, kIgnore };

/// Checks one "objects" entry against the world: success if object.attribute exists with that
/// kind, else MD0700 saying why ("unknown object \"cup9\"", "cup1 has no attribute \"rim\"");
/// the reader places it on its line.
using AttributeResolver = std::function<diag::Status(
    std::string_view object, std::string_view attribute, descriptor::AttributeKind kind)>;

/// A resolver that accepts exactly the (object, attribute) pairs of `geo`, with their kinds.
/// `geo` must outlive the resolver.
AttributeResolver resolver_for(const descriptor::GeometryStore& geo);

struct TraceReaderOptions {
  double max_gap = 0.5;  ///< s; a longer pause between samples sets TraceRecord::gap
  UnknownKeys unknown_keys = UnknownKeys::kError;
  std::size_t max_line_bytes = std::size_t{1} << 20;  ///< 1 MiB: bounds memory
  /// Validates "objects" entries; without one every name is accepted.
  AttributeResolver resolve;
};

enum class ReadStatus : std::uint8_t { kRecord, kEnd, kError };

/// A streaming reader over an input stream it does not own. An interface: the NDJSON and CSV
/// readers behind make_reader() keep their state to themselves.
class TraceReader {
 public:
  virtual ~TraceReader() = default;

  /// Reads the next record into `r` (reusing its storage). kError: error() says why; the
  /// next call goes on with the following line.
  virtual ReadStatus next(TraceRecord& r) = 0;

  /// The NDJSON header line, once read (the first next() reads it); CSV traces have none.
  virtual const std::optional<TraceHeader>& header() const = 0;
  virtual const TraceProblem& error() const = 0;
  virtual TraceFormat format() const = 0;
  /// Lines consumed so far.
  virtual std::size_t line() const = 0;
  /// The text of the line last read (the record next() returned, or the one it rejected).
  virtual std::string_view line_text() const = 0;
};

/// A reader for `in` in the given format.
std::unique_ptr<TraceReader> make_reader(std::istream& in, TraceFormat f,
                                         TraceReaderOptions opt = {});

/// A trace opened from a path ("-" = standard input), its format from the extension or, for
/// "-" and unknown extensions, from the content.
struct OpenedTrace {
  std::unique_ptr<std::istream> owned;  ///< the file stream, when not stdin
  std::unique_ptr<TraceReader> reader;  ///< null on error
  TraceProblem error;                   ///< kIo and MD0901 when the file cannot be opened
};
OpenedTrace open_trace(const std::string& path, TraceReaderOptions opt = {},
                       std::optional<TraceFormat> force = std::nullopt);

}  // namespace mdesc::trace
