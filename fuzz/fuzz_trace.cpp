// libFuzzer harness: a trace reader (NDJSON, or CSV when built with MDESC_FUZZ_TRACE_CSV) on
// arbitrary bytes, reading every line to the end as a validator does.
//
// Properties checked for every input, beyond "no crash, no leak, no hang":
// - next() consumes input: the number of calls is bounded by the number of lines;
// - every record it accepts is finite, in time order, with a unit orientation and a gap flag
//   that agrees with dt;
// - every error names a line within the input;
// - round trip: the accepted records, written with the NDJSON writer and read back, are the
//   same records (numbers compared to 1e-12, as quaternions are normalised again).

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "fuzz_support.hpp"
#include "mdesc/trace/reader.hpp"
#include "mdesc/trace/writer.hpp"

namespace {

using namespace mdesc;
using nlohmann::json;

bool finite(const Eigen::MatrixBase<Eigen::Vector3d>& v) { return v.allFinite(); }

/// Equal JSON values, numbers to a relative 1e-12.
bool same_json(const json& a, const json& b) {
  if (a.is_number() && b.is_number()) {
    const double x = a.get<double>(), y = b.get<double>();
    return std::abs(x - y) <= 1e-12 * std::max({1.0, std::abs(x), std::abs(y)});
  }
  if (a.type() != b.type() || a.size() != b.size()) return false;
  if (a.is_object()) {
    for (auto it = a.begin(); it != a.end(); ++it)
      if (!b.contains(it.key()) || !same_json(it.value(), b[it.key()])) return false;
    return true;
  }
  if (a.is_array()) {
    for (std::size_t i = 0; i < a.size(); ++i)
      if (!same_json(a[i], b[i])) return false;
    return true;
  }
  return a == b;
}

/// Reads everything; returns the accepted records (and the header, if any).
std::vector<trace::TraceRecord> read_all(std::string_view text, trace::TraceFormat format,
                                         trace::TraceReaderOptions options,
                                         std::optional<trace::TraceHeader>& header,
                                         std::size_t& errors) {
  std::istringstream in{std::string(text)};
  auto reader = trace::make_reader(in, format, std::move(options));
  const std::size_t lines =
      static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')) + 1;
  std::vector<trace::TraceRecord> records;
  trace::TraceRecord r;
  errors = 0;
  for (std::size_t calls = 0;; ++calls) {
    // One line per call at least, plus the CSV reader's one "no header" error at the end.
    mdesc::fuzz::require(calls <= lines + 1, "next() does not consume its input");
    const trace::ReadStatus status = reader->next(r);
    if (status == trace::ReadStatus::kEnd) break;
    if (status == trace::ReadStatus::kError) {
      ++errors;
      const trace::TraceProblem& e = reader->error();
      mdesc::fuzz::require(e.line <= lines, "an error names a line past the end");
      mdesc::fuzz::require(!e.message.empty(), "an error without a message");
      mdesc::fuzz::consume(trace::to_string(e, "t.trace"));
      continue;
    }
    records.push_back(r);
  }
  header = reader->header();
  return records;
}

void check_record(const trace::TraceRecord& r, const trace::TraceRecord* previous,
                  bool any_sample_before, double max_gap) {
  mdesc::fuzz::require(std::isfinite(r.t) && std::isfinite(r.dt), "non-finite t or dt");
  mdesc::fuzz::require(finite(r.position_W) && finite(r.linear_W), "non-finite sample");
  mdesc::fuzz::require(!r.angular_W || finite(*r.angular_W), "non-finite angular");
  if (r.orientation_W) {
    mdesc::fuzz::require(
        r.orientation_W->coeffs().allFinite() && std::abs(r.orientation_W->norm() - 1.0) < 1e-9,
        "orientation not unit");
  }
  mdesc::fuzz::require(!previous || r.t >= previous->t, "accepted records out of time order");
  mdesc::fuzz::require(r.dt >= 0.0, "negative dt");
  // The first sample's dt is the header's period: no gap whatever its length.
  const bool first_sample = r.has_sample && !any_sample_before;
  mdesc::fuzz::require(!r.has_sample || first_sample ? !r.gap : r.gap == (r.dt > max_gap),
                       "gap disagrees with dt");
  mdesc::fuzz::require(r.has_sample || r.label_change != trace::LabelChange::kNone || r.event ||
                           r.commit || !r.objects.empty(),
                       "an accepted record with nothing in it");
}

}  // namespace

void mdesc::fuzz::one_trace_input(std::string_view text, trace::TraceFormat format) {
  const std::size_t size = text.size();
  trace::TraceReaderOptions options;
  // Option variants chosen by the input's length, so the corpus covers each of them.
  if (size % 3 == 0) options.unknown_keys = trace::UnknownKeys::kIgnore;
  if (size % 5 == 0) options.max_line_bytes = 48;
  options.resolve = [](std::string_view object, std::string_view attribute,
                       descriptor::AttributeKind) -> diag::Status {
    if (object == "ghost")
      return diag::failure(diag::DiagId::TraceBadRecord, "unknown object \"ghost\"");
    if (attribute.empty())
      return diag::failure(diag::DiagId::TraceBadRecord, "an empty attribute name");
    return {};
  };
  const double max_gap = options.max_gap;

  std::optional<trace::TraceHeader> header;
  std::size_t errors = 0;
  std::vector<trace::TraceRecord> records = read_all(text, format, options, header, errors);
  bool any_sample = false;
  for (std::size_t i = 0; i < records.size(); ++i) {
    check_record(records[i], i ? &records[i - 1] : nullptr, any_sample, max_gap);
    any_sample = any_sample || records[i].has_sample;
  }

  // Round trip through the writer: the same records, in the same order, without errors.
  std::ostringstream written;
  trace::TraceWriter writer(written);
  if (header) writer.write_header(*header);
  for (const trace::TraceRecord& r : records) writer.write(r);
  mdesc::fuzz::require(writer.status().has_value(), "the writer failed on a string stream");

  std::optional<trace::TraceHeader> header2;
  std::size_t errors2 = 0;
  trace::TraceReaderOptions reread;
  reread.max_gap = max_gap;
  std::vector<trace::TraceRecord> again =
      read_all(written.str(), trace::TraceFormat::kNdjson, reread, header2, errors2);
  mdesc::fuzz::require(errors2 == 0, "the reader rejects what the writer wrote");
  mdesc::fuzz::require(again.size() == records.size(), "round trip changed the record count");
  mdesc::fuzz::require(header.has_value() == header2.has_value(), "round trip lost the header");
  for (std::size_t i = 0; i < records.size(); ++i) {
    const json a = json::parse(trace::format_record(records[i]));
    const json b = json::parse(trace::format_record(again[i]));
    mdesc::fuzz::require(same_json(a, b), "round trip changed a record");
    mdesc::fuzz::require(records[i].gap == again[i].gap, "round trip changed a gap");
    mdesc::fuzz::require(
        std::abs(records[i].dt - again[i].dt) <= 1e-9 * std::max(1.0, std::abs(records[i].dt)),
        "round trip changed dt");
  }
}

#ifndef MDESC_FUZZ_REPLAY
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
#ifdef MDESC_FUZZ_TRACE_CSV
  constexpr auto kFormat = mdesc::trace::TraceFormat::kCsv;
#else
  constexpr auto kFormat = mdesc::trace::TraceFormat::kNdjson;
#endif
  mdesc::fuzz::one_trace_input(std::string_view(reinterpret_cast<const char*>(data), size),
                               kFormat);
  return 0;
}
#endif
