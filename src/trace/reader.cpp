#include "mdesc/trace/reader.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <poll.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "mdesc/diag/expected.hpp"
#include "mdesc/diag/suggest.hpp"

namespace mdesc::trace {
namespace {

using nlohmann::json;

// Unit quaternions are accepted to this tolerance on |q| and then normalised.
constexpr double kQuaternionTolerance = 1e-3;

std::string did_you_mean(std::string_view word, std::span<const std::string_view> known) {
  if (auto m = diag::closest_match(word, known)) return fmt::format(" (did you mean \"{}\"?)", *m);
  return {};
}

std::string shown(double x) { return fmt::format("{}", x); }

}  // namespace

// ---- records, names -----------------------------------------------------------------------

void TraceRecord::clear() {
  line = 0;
  t = 0.0;
  has_sample = false;
  position_W.setZero();
  linear_W.setZero();
  angular_W.reset();
  orientation_W.reset();
  dt = 0.0;
  gap = false;
  label_change = LabelChange::kNone;
  label.clear();
  event.reset();
  commit.reset();
  objects.clear();
}

std::string_view event_name(EventKind e) { return e == EventKind::kGrasp ? "grasp" : "release"; }

std::string_view format_name(TraceFormat f) { return f == TraceFormat::kNdjson ? "ndjson" : "csv"; }

std::optional<TraceFormat> format_from_extension(std::string_view path) {
  auto ends = [&](std::string_view ext) {
    if (path.size() < ext.size()) return false;
    return std::equal(ext.rbegin(), ext.rend(), path.rbegin(), [](char a, char b) {
      return a == std::tolower(static_cast<unsigned char>(b));
    });
  };
  if (ends(".ndjson") || ends(".jsonl") || ends(".json")) return TraceFormat::kNdjson;
  if (ends(".csv")) return TraceFormat::kCsv;
  return std::nullopt;
}

TraceFormat format_from_content(std::string_view first_bytes) {
  for (char c : first_bytes) {
    if (c == ' ' || c == '\t' || c == '\r' || c == '\n') continue;
    return c == '{' ? TraceFormat::kNdjson : TraceFormat::kCsv;
  }
  return TraceFormat::kNdjson;  // empty input: either reads as an empty trace
}

std::string to_string(const TraceProblem& e, std::string_view file) {
  std::string out;
  if (!file.empty()) out = fmt::format("{}:", file);
  if (e.line) out += fmt::format("{}:", e.line);
  if (e.line && e.column) out += fmt::format("{}:", e.column);
  if (!out.empty()) out += ' ';
  return out + e.message;
}

// ---- the shared reader part ---------------------------------------------------------------

namespace {

/// What the NDJSON and CSV readers share: the line buffer, the position, the header, the last
/// error, and the checks every record passes once parsed.
class LineReader : public TraceReader {
 public:
  const std::optional<TraceHeader>& header() const final { return header_; }
  const TraceProblem& error() const final { return error_; }
  TraceFormat format() const final { return format_; }
  std::size_t line() const final { return line_no_; }
  std::string_view line_text() const final { return line_; }

 protected:
  LineReader(std::istream& in, TraceFormat f, TraceReaderOptions opt);
  /// Reads one physical line (without \n or \r\n) into line_; false at the end. A line over
  /// max_line_bytes is consumed to its end and reported through error_ (returns true,
  /// sets too_long_). A failing stream sets read_failed_ the same way.
  bool read_line();
  /// Shared checks once a record is parsed: time order, dt and gap. False on error.
  bool finish(TraceRecord& r);
  ReadStatus fail(TraceErrorKind kind, std::size_t column, std::string field, std::string message);

  std::istream& in_;
  TraceFormat format_;
  TraceReaderOptions opt_;
  std::string line_;
  bool too_long_ = false;
  /// The stream failed (a read error: EIO, a closed descriptor). read_line() then returns true
  /// once with this set, for next() to report as kIo, and false (the end) after that.
  bool read_failed_ = false;
  std::string read_error_;
  std::size_t line_no_ = 0;
  std::optional<TraceHeader> header_;
  TraceProblem error_;
  std::optional<double> last_t_;         // last good record
  std::optional<double> last_sample_t_;  // last good sample
};

LineReader::LineReader(std::istream& in, TraceFormat f, TraceReaderOptions opt)
    : in_(in), format_(f), opt_(std::move(opt)) {}

bool LineReader::read_line() {
  line_.clear();
  too_long_ = false;
  if (read_failed_) return false;  // reported once; then the trace ends
  std::streambuf* buf = in_.rdbuf();
  using Traits = std::char_traits<char>;
  // A file stream's buffer throws std::ios_failure when read() fails (EISDIR, EIO, EBADF):
  // that is an I/O error of the trace, reported like any other, not an exception.
  bool counted = false;
  try {
    int c = buf ? buf->sbumpc() : Traits::eof();
    if (c == Traits::eof()) return false;
    ++line_no_;
    counted = true;
    // Consumed to the newline so that later lines keep their numbers, but not forever: a
    // line with no end in sight (/dev/zero) is a read error of the trace.
    std::size_t skipped = 0;
    for (; c != Traits::eof() && c != '\n'; c = buf->sbumpc()) {
      if (line_.size() < opt_.max_line_bytes) {
        line_.push_back(static_cast<char>(c));
      } else if (++skipped > 16 * opt_.max_line_bytes) {
        read_failed_ = true;
        read_error_ =
            fmt::format("cannot read the trace: a line of more than {} bytes without an end",
                        16 * opt_.max_line_bytes);
        return true;
      } else {
        too_long_ = true;  // keep consuming to the newline, store nothing more
      }
    }
  } catch (const std::ios_base::failure&) {
    if (!counted) ++line_no_;  // the error is about the line being read
    read_failed_ = true;
    read_error_ =
        fmt::format("cannot read the trace: {}", errno ? std::strerror(errno) : "read error");
    return true;
  }
  if (!line_.empty() && line_.back() == '\r') line_.pop_back();
  // A UTF-8 byte-order mark (spreadsheet exports) is not part of the first line's text.
  if (line_no_ == 1 && line_.starts_with("\xEF\xBB\xBF")) line_.erase(0, 3);
  return true;
}

ReadStatus LineReader::fail(TraceErrorKind kind, std::size_t column, std::string field,
                            std::string message) {
  error_ = TraceProblem{.line = line_no_,
                        .column = column,
                        .message = std::move(message),
                        .kind = kind,
                        .field = std::move(field),
                        .text = line_};
  return ReadStatus::kError;
}

bool LineReader::finish(TraceRecord& r) {
  r.line = line_no_;
  if (last_t_ && r.t < *last_t_) {
    fail(TraceErrorKind::kDecreasingTime, 0, "t",
         fmt::format("time goes backwards: t = {} after t = {}", shown(r.t), shown(*last_t_)));
    return false;
  }
  if (r.has_sample) {
    if (last_sample_t_) {
      r.dt = r.t - *last_sample_t_;
      r.gap = r.dt > opt_.max_gap;
    } else {
      r.dt = header_ && header_->period ? *header_->period : 0.0;
    }
    last_sample_t_ = r.t;
  }
  last_t_ = r.t;
  return true;
}

bool blank(std::string_view s) {
  return std::all_of(s.begin(), s.end(), [](char c) { return c == ' ' || c == '\t'; });
}

// A quaternion [x, y, z, w] that must be unit to kQuaternionTolerance; MD0700 (the caller
// places it on its line) when it is not.
diag::Expected<Eigen::Quaterniond> unit_quaternion(const double q[4]) {
  const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  if (!(n > 0.0))
    return diag::failure(diag::DiagId::TraceBadRecord, "the orientation quaternion is zero");
  if (std::abs(n - 1.0) > kQuaternionTolerance)
    return diag::failure(diag::DiagId::TraceBadRecord,
                         fmt::format("the orientation quaternion has norm {:.6g}; it must be a "
                                     "unit quaternion [x, y, z, w]",
                                     n));
  return Eigen::Quaterniond(q[3] / n, q[0] / n, q[1] / n, q[2] / n);
}

// Offset of the first byte of `s` that is not part of well-formed UTF-8 (RFC 3629: no
// overlong forms, no surrogates, nothing above U+10FFFF); nullopt when all of it is.
std::optional<std::size_t> invalid_utf8_at(std::string_view s) {
  std::size_t i = 0;
  while (i < s.size()) {
    const auto b = static_cast<unsigned char>(s[i]);
    if (b < 0x80) {
      ++i;
      continue;
    }
    std::size_t len = 0;
    unsigned char lo = 0x80, hi = 0xBF;  // allowed range of the second byte
    if (b >= 0xC2 && b <= 0xDF)
      len = 2;
    else if (b >= 0xE0 && b <= 0xEF)
      len = 3, lo = b == 0xE0 ? 0xA0 : 0x80, hi = b == 0xED ? 0x9F : 0xBF;
    else if (b >= 0xF0 && b <= 0xF4)
      len = 4, lo = b == 0xF0 ? 0x90 : 0x80, hi = b == 0xF4 ? 0x8F : 0xBF;
    else
      return i;
    if (i + len > s.size()) return i;
    for (std::size_t k = 1; k < len; ++k) {
      const auto c = static_cast<unsigned char>(s[i + k]);
      if (k == 1 ? (c < lo || c > hi) : (c < 0x80 || c > 0xBF)) return i;
    }
    i += len;
  }
  return std::nullopt;
}

std::optional<EventKind> parse_event(std::string_view s) {
  if (s == "grasp") return EventKind::kGrasp;
  if (s == "release") return EventKind::kRelease;
  return std::nullopt;
}

// ---- NDJSON ---------------------------------------------------------------------------------

constexpr std::array<std::string_view, 9> kRecordKeys = {
    "t", "position", "linear", "angular", "orientation", "label", "event", "commit", "objects"};
constexpr std::array<std::string_view, 3> kHeaderKeys = {"mdesc_trace", "world", "period"};

class NdjsonReader final : public LineReader {
 public:
  NdjsonReader(std::istream& in, TraceReaderOptions opt)
      : LineReader(in, TraceFormat::kNdjson, std::move(opt)) {}

  ReadStatus next(TraceRecord& r) override {
    for (;;) {
      if (!read_line()) return ReadStatus::kEnd;
      if (read_failed_) return fail(TraceErrorKind::kIo, 0, "", read_error_);
      if (too_long_)
        return fail(TraceErrorKind::kLineTooLong, 0, "",
                    fmt::format("the line is longer than {} bytes", opt_.max_line_bytes));
      if (blank(line_)) continue;
      const bool first = !seen_content_;
      seen_content_ = true;
      json j;
      if (!parse(j)) return ReadStatus::kError;
      if (j.contains("mdesc_trace")) {
        if (!first)
          return fail(TraceErrorKind::kBadHeader, column_of("mdesc_trace"), "mdesc_trace",
                      "a header line (\"mdesc_trace\") may only be the first line");
        if (!read_header(j)) return ReadStatus::kError;
        continue;
      }
      r.clear();
      if (!read_record(j, r) || !finish(r)) return ReadStatus::kError;
      return ReadStatus::kRecord;
    }
  }

 private:
  // Parses line_ into an object, rejecting duplicate top-level keys (nlohmann keeps the
  // last one silently).
  bool parse(json& j) {
    bool duplicate = false;
    std::string dup_key;
    keys_.clear();
    auto cb = [&](int depth, json::parse_event_t ev, json& parsed) {
      if (ev == json::parse_event_t::key && depth == 1) {
        const auto& k = parsed.get_ref<const std::string&>();
        if (std::find(keys_.begin(), keys_.end(), k) != keys_.end() && !duplicate) {
          duplicate = true;
          dup_key = k;
        }
        keys_.push_back(k);
      }
      return true;
    };
    try {
      j = json::parse(line_, cb);
    } catch (const json::parse_error& e) {
      std::string what = e.what();
      // "[json.exception.parse_error.101] parse error at line 1, column 7: syntax error ..."
      if (auto p = what.find("syntax error"); p != std::string::npos) what = what.substr(p);
      fail(TraceErrorKind::kBadJson, e.byte > 0 ? e.byte : 0, "", "invalid JSON: " + what);
      return false;
    } catch (const json::exception& e) {  // e.g. a number too large to represent
      std::string what = e.what();
      if (auto p = what.find("] "); p != std::string::npos) what = what.substr(p + 2);
      fail(TraceErrorKind::kBadJson, 0, "", "invalid JSON: " + what);
      return false;
    }
    if (!j.is_object()) {
      fail(TraceErrorKind::kBadJson, 1, "",
           fmt::format("a trace line must be a JSON object {{...}}, got {}", j.type_name()));
      return false;
    }
    if (duplicate) {
      fail(TraceErrorKind::kBadJson, column_of(dup_key), dup_key,
           fmt::format("the key \"{}\" appears twice", dup_key));
      return false;
    }
    return true;
  }

  // 1-based column of "key" in the current line (0 if not found).
  std::size_t column_of(std::string_view key) const {
    const std::string quoted = fmt::format("\"{}\"", key);
    const auto p = line_.find(quoted);
    return p == std::string::npos ? 0 : p + 1;
  }

  bool bad(std::string_view key, std::string message,
           TraceErrorKind kind = TraceErrorKind::kBadValue) {
    fail(kind, column_of(key), std::string(key), std::move(message));
    return false;
  }

  bool check_keys(const json& j, std::span<const std::string_view> known) {
    if (opt_.unknown_keys == UnknownKeys::kIgnore) return true;
    for (const auto& [key, value] : j.items()) {
      if (std::find(known.begin(), known.end(), key) != known.end()) continue;
      return bad(key, fmt::format("unknown key \"{}\"{}", key, did_you_mean(key, known)),
                 TraceErrorKind::kUnknownKey);
    }
    return true;
  }

  bool number(const json& j, std::string_view key, std::string_view what, double& out) {
    if (!j.is_number())
      return bad(key,
                 fmt::format("\"{}\" must be a number ({}), got {}", key, what, j.type_name()));
    out = j.get<double>();
    if (!std::isfinite(out)) return bad(key, fmt::format("\"{}\" is not finite", key));
    return true;
  }

  bool vector(const json& j, std::string_view key, std::size_t n, const char* units, double* out) {
    if (!j.is_array() || j.size() != n)
      return bad(key, j.is_array()
                          ? fmt::format("\"{}\" needs {} numbers, got {}", key, n, j.size())
                          : fmt::format("\"{}\" must be an array of {} numbers ({}), "
                                        "got {}",
                                        key, n, units, j.type_name()));
    for (std::size_t k = 0; k < n; ++k) {
      if (!j[k].is_number())
        return bad(key,
                   fmt::format("\"{}\"[{}] must be a number, got {}", key, k, j[k].type_name()));
      out[k] = j[k].get<double>();
      if (!std::isfinite(out[k])) return bad(key, fmt::format("\"{}\"[{}] is not finite", key, k));
    }
    return true;
  }

  bool read_header(const json& j) {
    if (!check_keys(j, kHeaderKeys)) return false;
    TraceHeader h;
    const json& v = j["mdesc_trace"];
    if (!v.is_number_integer() || v.get<std::int64_t>() != 1)
      return bad("mdesc_trace",
                 fmt::format("unsupported trace version {} (this mdesc reads version 1)", v.dump()),
                 TraceErrorKind::kBadHeader);
    if (j.contains("world")) {
      if (!j["world"].is_string())
        return bad("world", "\"world\" must be a file name (a string)", TraceErrorKind::kBadHeader);
      h.world = j["world"].get<std::string>();
    }
    if (j.contains("period")) {
      double p = 0;
      if (!number(j["period"], "period", "seconds", p)) return false;
      if (!(p > 0.0))
        return bad("period", "\"period\" must be > 0 (s)", TraceErrorKind::kBadHeader);
      h.period = p;
    }
    header_ = h;
    return true;
  }

  bool read_objects(const json& j, TraceRecord& r) {
    if (!j.is_object() || j.empty())
      return bad("objects",
                 "\"objects\" must be an object {\"OBJECT\": {\"ATTRIBUTE\": VALUE, ...}, ...}");
    for (const auto& [object, attrs] : j.items()) {
      const std::string opath = descriptor::json_pointer_append("/objects", object);
      if (!attrs.is_object() || attrs.empty()) {
        fail(TraceErrorKind::kBadValue, column_of(object), opath,
             fmt::format("{}: an object's entry must be an object of attribute values", opath));
        return false;
      }
      for (const auto& [attribute, value] : attrs.items()) {
        const std::string apath = descriptor::json_pointer_append(opath, attribute);
        issues_.clear();
        descriptor::AttributeValue v = descriptor::PointAttr{Eigen::Vector3d::Zero()};
        if (!descriptor::parse_attribute_json(value, apath, v, issues_)) {
          const auto it = std::find_if(issues_.begin(), issues_.end(), [](const auto& i) {
            return i.severity == descriptor::JsonIssue::Severity::kError;
          });
          fail(TraceErrorKind::kBadAttribute, column_of(attribute), it->path,
               it->path + ": " + it->message);
          return false;
        }
        if (opt_.resolve) {
          if (auto known = opt_.resolve(object, attribute, descriptor::kind_of(v)); !known) {
            fail(TraceErrorKind::kUnknownObject, column_of(attribute), apath,
                 apath + ": " + known.error().message);
            return false;
          }
        }
        r.objects.push_back({object, attribute, std::move(v)});
      }
    }
    return true;
  }

  bool read_record(const json& j, TraceRecord& r) {
    if (!check_keys(j, kRecordKeys)) return false;
    if (!j.contains("t"))
      return bad("t", "missing \"t\" (the time in seconds)", TraceErrorKind::kMissingField);
    if (!number(j["t"], "t", "seconds", r.t)) return false;

    const bool has_p = j.contains("position"), has_v = j.contains("linear");
    if (has_p != has_v)
      return bad(has_p ? "position" : "linear",
                 fmt::format("a sample needs \"{}\" as well as \"{}\"",
                             has_p ? "linear" : "position", has_p ? "position" : "linear"),
                 TraceErrorKind::kMissingField);
    if (has_p) {
      r.has_sample = true;
      if (!vector(j["position"], "position", 3, "m", r.position_W.data()) ||
          !vector(j["linear"], "linear", 3, "m/s", r.linear_W.data()))
        return false;
      if (j.contains("angular")) {
        Eigen::Vector3d w;
        if (!vector(j["angular"], "angular", 3, "rad/s", w.data())) return false;
        r.angular_W = w;
      }
      if (j.contains("orientation")) {
        double q[4];
        if (!vector(j["orientation"], "orientation", 4, "x, y, z, w", q)) return false;
        const auto unit = unit_quaternion(q);
        if (!unit) return bad("orientation", unit.error().message);
        r.orientation_W = *unit;
      }
    } else {
      for (const char* k : {"angular", "orientation"})
        if (j.contains(k))
          return bad(k,
                     fmt::format("\"{}\" belongs to a sample: the line needs \"position\" and "
                                 "\"linear\" too",
                                 k),
                     TraceErrorKind::kMissingField);
    }
    if (j.contains("label")) {
      const json& l = j["label"];
      if (l.is_null()) {
        r.label_change = LabelChange::kNull;
      } else if (l.is_string() && !l.get_ref<const std::string&>().empty()) {
        r.label_change = LabelChange::kAction;
        r.label = l.get<std::string>();
      } else {
        return bad("label", "\"label\" must be a grounded action (a string) or null");
      }
    }
    if (j.contains("event")) {
      const json& e = j["event"];
      const auto kind = e.is_string() ? parse_event(e.get_ref<const std::string&>()) : std::nullopt;
      if (!kind)
        return bad("event",
                   fmt::format("unknown event {} (expected \"grasp\" or \"release\")", e.dump()));
      r.event = kind;
    }
    if (j.contains("commit")) {
      const json& c = j["commit"];
      if (!c.is_string() || c.get_ref<const std::string&>().empty())
        return bad("commit", "\"commit\" must be a grounded action (a non-empty string)");
      r.commit = c.get<std::string>();
    }
    if (j.contains("objects") && !read_objects(j["objects"], r)) return false;
    if (!r.has_sample && r.label_change == LabelChange::kNone && !r.event && !r.commit &&
        r.objects.empty())
      return bad("t",
                 "the line has only a time: expected a sample (position, linear), a label, an "
                 "event, a commit or objects",
                 TraceErrorKind::kEmptyRecord);
    return true;
  }

  bool seen_content_ = false;
  std::vector<std::string> keys_;
  std::vector<descriptor::JsonIssue> issues_;
};

// ---- CSV ------------------------------------------------------------------------------------

enum Col : int {
  kT,
  kX,
  kY,
  kZ,
  kVx,
  kVy,
  kVz,
  kWx,
  kWy,
  kWz,
  kQx,
  kQy,
  kQz,
  kQw,
  kLabel,
  kEvent,
  kCommit,
  kColCount
};
constexpr std::array<std::string_view, kColCount> kColumns = {
    "t",  "x",  "y",  "z",  "vx", "vy",    "vz",    "wx",    "wy",
    "wz", "qx", "qy", "qz", "qw", "label", "event", "commit"};
constexpr int kRequired = kVz + 1;  // t, x, y, z, vx, vy, vz

class CsvReader final : public LineReader {
 public:
  CsvReader(std::istream& in, TraceReaderOptions opt)
      : LineReader(in, TraceFormat::kCsv, std::move(opt)) {
    col_of_.fill(-1);
  }

  ReadStatus next(TraceRecord& r) override {
    for (;;) {
      if (!read_line()) {
        // Even an empty CSV trace has its header row (docs/formats.md: the header row is required).
        if (!have_header_ && !header_error_reported_ && !read_failed_) {
          header_error_reported_ = true;
          return fail(TraceErrorKind::kCsvHeader, 0, "",
                      "a CSV trace needs a header row (t,x,y,z,vx,vy,vz,...)");
        }
        return ReadStatus::kEnd;
      }
      if (too_long_)
        return fail(TraceErrorKind::kLineTooLong, 0, "",
                    fmt::format("the line is longer than {} bytes", opt_.max_line_bytes));
      if (read_failed_) return fail(TraceErrorKind::kIo, 0, "", read_error_);
      if (blank(line_)) continue;
      if (!split()) return ReadStatus::kError;
      if (!have_header_) {
        if (!read_header_row()) return ReadStatus::kError;
        continue;
      }
      r.clear();
      if (!read_row(r) || !finish(r)) return ReadStatus::kError;
      return ReadStatus::kRecord;
    }
  }

 private:
  struct Cell {
    std::string text;
    std::size_t column;  // 1-based byte column of the cell's start
  };

  // RFC 4180 cells: "..." quoted with "" for a quote; unquoted cells are trimmed of spaces.
  bool split() {
    n_cells_ = 0;
    std::size_t i = 0;
    const std::size_t n = line_.size();
    for (;;) {
      if (n_cells_ == cells_.size()) cells_.emplace_back();
      Cell& c = cells_[n_cells_++];
      c.text.clear();
      while (i < n && line_[i] == ' ') ++i;
      c.column = i + 1;
      if (i < n && line_[i] == '"') {
        ++i;
        for (;;) {
          if (i >= n) {
            fail(TraceErrorKind::kBadValue, c.column, "", "a quoted cell is not closed");
            return false;
          }
          if (line_[i] == '"') {
            if (i + 1 < n && line_[i + 1] == '"') {
              c.text.push_back('"');
              i += 2;
              continue;
            }
            ++i;
            break;
          }
          c.text.push_back(line_[i++]);
        }
        while (i < n && line_[i] == ' ') ++i;
        if (i < n && line_[i] != ',') {
          fail(TraceErrorKind::kBadValue, i + 1, "", "text after a quoted cell's closing quote");
          return false;
        }
      } else {
        while (i < n && line_[i] != ',') c.text.push_back(line_[i++]);
        while (!c.text.empty() && (c.text.back() == ' ' || c.text.back() == '\t'))
          c.text.pop_back();
      }
      if (i >= n) return true;
      ++i;  // the comma
    }
  }

  bool read_header_row() {
    have_header_ = true;
    for (std::size_t k = 0; k < n_cells_; ++k) {
      const std::string& name = cells_[k].text;
      const auto it = std::find(kColumns.begin(), kColumns.end(), name);
      if (it == kColumns.end()) {
        if (opt_.unknown_keys == UnknownKeys::kIgnore) continue;
        // A header must name columns: a first row of numbers means the header is missing.
        std::string message =
            std::isdigit(static_cast<unsigned char>(name.empty() ? 'x' : name[0])) ||
                    (name.size() > 1 && name[0] == '-')
                ? "a CSV trace needs a header row first (t,x,y,z,vx,vy,vz,...)"
                : fmt::format("unknown column \"{}\"{}", name, did_you_mean(name, kColumns));
        fail(TraceErrorKind::kUnknownKey, cells_[k].column, name, std::move(message));
        return false;
      }
      const int col = static_cast<int>(it - kColumns.begin());
      if (col_of_[col] >= 0) {
        fail(TraceErrorKind::kCsvHeader, cells_[k].column, name,
             fmt::format("the column \"{}\" appears twice", name));
        return false;
      }
      col_of_[col] = static_cast<int>(k);
    }
    std::string missing;
    for (int c = 0; c < kRequired; ++c)
      if (col_of_[c] < 0) missing += (missing.empty() ? "" : ", ") + std::string(kColumns[c]);
    if (!missing.empty()) {
      fail(TraceErrorKind::kCsvHeader, 1, missing,
           fmt::format("the header lacks required column(s) {} (required: t,x,y,z,vx,vy,vz)",
                       missing));
      return false;
    }
    header_cells_ = n_cells_;
    return true;
  }

  const Cell* cell(int col) const {
    const int k = col_of_[col];
    return k < 0 || cells_[k].text.empty() ? nullptr : &cells_[k];
  }

  bool number(int col, double& out) {
    const Cell& c = *cell(col);
    std::string_view s = c.text;
    if (!s.empty() && s[0] == '+') s.remove_prefix(1);
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
    if (ec != std::errc() || end != s.data() + s.size()) {
      fail(TraceErrorKind::kBadValue, c.column, std::string(kColumns[col]),
           fmt::format("{}: \"{}\" is not a number", kColumns[col], c.text));
      return false;
    }
    if (!std::isfinite(out)) {
      fail(TraceErrorKind::kBadValue, c.column, std::string(kColumns[col]),
           fmt::format("{}: \"{}\" is not finite", kColumns[col], c.text));
      return false;
    }
    return true;
  }

  // Columns [first, first + n): all present (true, read into out), all empty (false,
  // present = false), or an error.
  bool group(int first, int n, double* out, bool& present) {
    int count = 0;
    for (int c = first; c < first + n; ++c) count += cell(c) != nullptr;
    present = count == n;
    if (count != 0 && count != n) {
      std::string names;
      for (int c = first; c < first + n; ++c)
        names += (names.empty() ? "" : ", ") + std::string(kColumns[c]);
      const int at = [&] {
        for (int c = first; c < first + n; ++c)
          if (!cell(c)) return c;
        return first;
      }();
      fail(TraceErrorKind::kMissingField, col_of_[at] >= 0 ? cells_[col_of_[at]].column : 0,
           std::string(kColumns[at]),
           fmt::format("{} must be all given or all empty; {} is empty", names, kColumns[at]));
      return false;
    }
    for (int c = first; present && c < first + n; ++c)
      if (!number(c, out[c - first])) return false;
    return true;
  }

  bool read_row(TraceRecord& r) {
    if (n_cells_ != header_cells_) {
      fail(TraceErrorKind::kCellCount, 0, "",
           fmt::format("the row has {} cells, the header has {}", n_cells_, header_cells_));
      return false;
    }
    if (!cell(kT)) {
      fail(TraceErrorKind::kMissingField, cells_[col_of_[kT]].column, "t",
           "t is empty: every row needs the time in seconds");
      return false;
    }
    if (!number(kT, r.t)) return false;
    double pos[3], vel[3];
    bool has_p = false, has_v = false;
    if (!group(kX, 3, pos, has_p) || !group(kVx, 3, vel, has_v)) return false;
    if (has_p != has_v) {
      const int at = has_p ? kVx : kX;
      fail(TraceErrorKind::kMissingField, cells_[col_of_[at]].column, std::string(kColumns[at]),
           has_p ? "a sample needs vx, vy, vz as well as x, y, z"
                 : "a sample needs x, y, z as well as vx, vy, vz");
      return false;
    }
    bool has_w = false, has_q = false;
    double w[3], q[4];
    if (col_of_[kWx] >= 0 || col_of_[kWy] >= 0 || col_of_[kWz] >= 0)
      if (!group(kWx, 3, w, has_w)) return false;
    if (col_of_[kQx] >= 0 || col_of_[kQy] >= 0 || col_of_[kQz] >= 0 || col_of_[kQw] >= 0)
      if (!group(kQx, 4, q, has_q)) return false;
    if ((has_w || has_q) && !has_p) {
      const int at = has_w ? kWx : kQx;
      fail(TraceErrorKind::kMissingField, cells_[col_of_[at]].column, std::string(kColumns[at]),
           "angular velocity and orientation belong to a sample: x, y, z and vx, vy, vz are "
           "empty");
      return false;
    }
    if (has_p) {
      r.has_sample = true;
      r.position_W = Eigen::Vector3d(pos[0], pos[1], pos[2]);
      r.linear_W = Eigen::Vector3d(vel[0], vel[1], vel[2]);
      if (has_w) r.angular_W = Eigen::Vector3d(w[0], w[1], w[2]);
      if (has_q) {
        const auto unit = unit_quaternion(q);
        if (!unit) {
          fail(TraceErrorKind::kBadValue, cells_[col_of_[kQx]].column, "qx", unit.error().message);
          return false;
        }
        r.orientation_W = *unit;
      }
    }
    // Actions are text: the NDJSON writer (and every JSON output) needs them as UTF-8.
    for (int col : {kLabel, kCommit}) {
      const Cell* c = cell(col);
      if (!c) continue;
      if (const auto at = invalid_utf8_at(c->text)) {
        fail(TraceErrorKind::kBadValue, c->column, std::string(kColumns[col]),
             fmt::format("{}: byte 0x{:02X} is not valid UTF-8 text", kColumns[col],
                         static_cast<unsigned char>(c->text[*at])));
        return false;
      }
    }
    if (const Cell* l = cell(kLabel)) {
      if (l->text == "null") {
        r.label_change = LabelChange::kNull;
      } else {
        r.label_change = LabelChange::kAction;
        r.label = l->text;
      }
    }
    if (const Cell* e = cell(kEvent)) {
      r.event = parse_event(e->text);
      if (!r.event) {
        fail(TraceErrorKind::kBadValue, e->column, "event",
             fmt::format("unknown event \"{}\" (expected grasp or release)", e->text));
        return false;
      }
    }
    if (const Cell* c = cell(kCommit)) r.commit = c->text;
    if (!r.has_sample && r.label_change == LabelChange::kNone && !r.event && !r.commit) {
      fail(TraceErrorKind::kEmptyRecord, cells_[col_of_[kT]].column, "t",
           "the row has only a time: expected a sample (x..vz), a label, an event or a commit");
      return false;
    }
    return true;
  }

  bool have_header_ = false;
  bool header_error_reported_ = false;
  std::array<int, kColCount> col_of_{};  // column -> cell index, -1 if absent
  std::size_t header_cells_ = 0;
  std::vector<Cell> cells_;  // reused; only the first n_cells_ are this row's
  std::size_t n_cells_ = 0;
};

diag::Diagnostic unknown_attribute(std::string message) {
  return diag::failure(diag::DiagId::TraceBadRecord, std::move(message));
}

}  // namespace

AttributeResolver resolver_for(const descriptor::GeometryStore& geo) {
  return [&geo](std::string_view object, std::string_view attribute,
                descriptor::AttributeKind kind) -> diag::Status {
    const auto id = geo.find(object, attribute);
    if (!id) {
      if (!geo.has_object(object))
        return unknown_attribute(fmt::format(
            "unknown object \"{}\" (no object of the world has attributes by that name)", object));
      return unknown_attribute(fmt::format("{} has no attribute \"{}\"", object, attribute));
    }
    if (geo.kind(*id) != kind)
      return unknown_attribute(fmt::format("{} {} is a {} in the world, not a {}", object,
                                           attribute, descriptor::kind_name(geo.kind(*id)),
                                           descriptor::kind_name(kind)));
    return {};
  };
}

std::unique_ptr<TraceReader> make_reader(std::istream& in, TraceFormat f, TraceReaderOptions opt) {
  if (f == TraceFormat::kCsv) return std::make_unique<CsvReader>(in, std::move(opt));
  return std::make_unique<NdjsonReader>(in, std::move(opt));
}

namespace {

/// The trace cannot be opened: a problem at no line, MD0901 (FileUnavailable).
TraceProblem cannot_open(std::string message) {
  return TraceProblem{.id = diag::DiagId::FileUnavailable,
                      .message = std::move(message),
                      .kind = TraceErrorKind::kIo};
}

}  // namespace

OpenedTrace open_trace(const std::string& path, TraceReaderOptions opt,
                       std::optional<TraceFormat> force) {
  OpenedTrace out;
  if (path == "-" && ::fcntl(0, F_GETFD) == -1) {
    out.error = cannot_open("cannot read standard input: it is closed");
    return out;
  }
  std::istream* in = &std::cin;
  if (path != "-") {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) {
      out.error = cannot_open(fmt::format("cannot open {}: is a directory", path));
      return out;
    }
    // An ifstream on a FIFO without a writer waits in open() forever. Hold a non-blocking read
    // end and wait a bounded time for data; the writer then exists and open() returns at once.
    struct stat st {};
    if (::stat(path.c_str(), &st) == 0 && S_ISFIFO(st.st_mode)) {
      const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
      pollfd p{fd, POLLIN, 0};
      int rc = -1;
      if (fd >= 0) {
        while ((rc = ::poll(&p, 1, 10'000)) < 0 && errno == EINTR) {
        }
      }
      if (rc <= 0) {
        if (fd >= 0) ::close(fd);
        out.error = cannot_open(
            fmt::format("cannot read {}: a FIFO that no process writes (waited 10 s)", path));
        return out;
      }
      auto file = std::make_unique<std::ifstream>(path, std::ios::binary);
      ::close(fd);
      if (!*file) {
        out.error = cannot_open(fmt::format("cannot open {}: {}", path, std::strerror(errno)));
        return out;
      }
      in = file.get();
      out.owned = std::move(file);
    }
    auto file = out.owned ? nullptr : std::make_unique<std::ifstream>(path, std::ios::binary);
    if (file && !*file) {
      out.error = cannot_open(fmt::format("cannot open {}: {}", path, std::strerror(errno)));
      return out;
    }
    if (file) {
      in = file.get();
      out.owned = std::move(file);
    }
  }
  std::optional<TraceFormat> f = force;
  if (!f && path != "-") f = format_from_extension(path);
  if (!f) {
    // Look at the first byte without consuming it (a pipe cannot be rewound); a blank first
    // byte means NDJSON, whose reader skips blank lines.
    const int c = in->peek();
    const char first = c == std::char_traits<char>::eof() ? ' ' : static_cast<char>(c);
    f = format_from_content(std::string_view(&first, 1));
  }
  out.reader = make_reader(*in, *f, std::move(opt));
  return out;
}

}  // namespace mdesc::trace
