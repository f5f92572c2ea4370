// The JSON renderer. The schema is documented in man/mdesc-lint.1 ("JSON OUTPUT") and is
// stable: fields may be added, never renamed or removed, and "version" changes otherwise.
//
// The document is written straight into a string, with the layout of nlohmann's dump(2)
// (two-space indent, "key": value, [] and {} when empty). Building nlohmann's DOM first and
// dumping it was most of `mdesc lint --format json` and of the PDDL fuzzer's time, for a
// document whose shape is fixed. DiagRenderJson.* checks the output byte for byte against a
// DOM-built rendering of the same diagnostics.

#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "mdesc/diag/render.hpp"
#include "render_util.hpp"

namespace mdesc::diag {
namespace {

/// True when `text` is valid UTF-8 (the strict form: no overlong sequences, surrogates or
/// code points beyond U+10FFFF), which is what nlohmann's serializer accepts as it is.
bool valid_utf8(std::string_view text) {
  for (std::size_t i = 0; i < text.size();) {
    if (static_cast<unsigned char>(text[i]) < 0x80) {
      ++i;
      continue;
    }
    const source::CodePoint cp = source::decode_utf8(text, i);
    if (cp.length == 0) return false;
    i += cp.length;
  }
  return true;
}

/// Writes a JSON document with the layout of nlohmann's dump(2). Containers open with
/// begin_*; a value inside an object follows key().
class PrettyWriter {
 public:
  void begin_object() { open('{'); }
  void end_object() { close('}'); }
  void begin_array() { open('['); }
  void end_array() { close(']'); }

  void key(std::string_view name) {
    element();
    put_string(name);
    out_ += ": ";
    after_key_ = true;
  }
  void value(std::string_view s) {
    element();
    put_string(s);
  }
  void value(std::uint64_t n) {
    element();
    out_ += std::to_string(n);
  }
  void null() {
    element();
    out_ += "null";
  }

  void reserve(std::size_t bytes) { out_.reserve(bytes); }
  std::string take() { return std::move(out_); }

 private:
  void open(char bracket) {
    element();
    out_ += bracket;
    empty_.push_back(true);
  }
  void close(char bracket) {
    const bool was_empty = empty_.back();
    empty_.pop_back();
    if (!was_empty) {
      out_ += '\n';
      out_.append(2 * empty_.size(), ' ');
    }
    out_ += bracket;
  }
  /// Starts a value: after a key it follows on the same line; in a container it goes on a
  /// line of its own, after a comma unless it is the first.
  void element() {
    if (after_key_) {
      after_key_ = false;
      return;
    }
    if (empty_.empty()) return;  // the document itself
    out_ += empty_.back() ? "\n" : ",\n";
    empty_.back() = false;
    out_.append(2 * empty_.size(), ' ');
  }
  static bool needs_escape(char c) {
    return c == '"' || c == '\\' || static_cast<unsigned char>(c) < 0x20;
  }
  void put_string(std::string_view s) {
    if (!valid_utf8(s)) {
      // Invalid bytes become U+FFFD the way nlohmann's error_handler_t::replace does it;
      // rare (source text that is not UTF-8), so its serializer does the work.
      out_ += nlohmann::json(std::string(s))
                  .dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
      return;
    }
    out_ += '"';
    for (std::size_t i = 0; i < s.size(); ++i) {
      // What needs no escape is copied a run at a time.
      std::size_t end = i;
      while (end < s.size() && !needs_escape(s[end])) ++end;
      out_.append(s.substr(i, end - i));
      if (end == s.size()) break;
      i = end;
      const char c = s[i];
      switch (c) {
        case '"':
          out_ += "\\\"";
          break;
        case '\\':
          out_ += "\\\\";
          break;
        case '\b':
          out_ += "\\b";
          break;
        case '\f':
          out_ += "\\f";
          break;
        case '\n':
          out_ += "\\n";
          break;
        case '\r':
          out_ += "\\r";
          break;
        case '\t':
          out_ += "\\t";
          break;
        default: {  // the other control characters
          static constexpr char kHex[] = "0123456789abcdef";
          out_ += "\\u00";
          out_ += kHex[(c >> 4) & 0xF];
          out_ += kHex[c & 0xF];
        }
      }
    }
    out_ += '"';
  }

  std::string out_;
  std::vector<bool> empty_;  // per open container: nothing written in it yet
  bool after_key_ = false;
};

void put_position(PrettyWriter& w, const source::SourceManager& sm, source::FileId file,
                  std::uint32_t offset) {
  const detail::Position p = detail::position(sm, file, offset);
  w.begin_object();
  w.key("line");
  w.value(p.line);
  w.key("column");
  w.value(p.column);
  w.key("offset");
  w.value(p.offset);
  w.end_object();
}

/// Writes "file", "begin" and "end" (null for a range without location).
void put_range(PrettyWriter& w, const source::SourceManager& sm, source::SourceRange r) {
  if (!r.valid()) {
    for (const char* name : {"file", "begin", "end"}) {
      w.key(name);
      w.null();
    }
    return;
  }
  r = detail::clamp(sm, r);
  w.key("file");
  w.value(sm.name(r.file));
  w.key("begin");
  put_position(w, sm, r.file, r.begin);
  w.key("end");
  put_position(w, sm, r.file, r.end);
}

/// A label, note or fix-it: its range and one text. Labels and fix-its give the range first,
/// notes their text (the schema's key order).
void put_part(PrettyWriter& w, const source::SourceManager& sm, source::SourceRange range,
              std::string_view key, std::string_view text, bool range_first) {
  w.begin_object();
  if (range_first) put_range(w, sm, range);
  w.key(key);
  w.value(text);
  if (!range_first) put_range(w, sm, range);
  w.end_object();
}

void put_diagnostic(PrettyWriter& w, const source::SourceManager& sm, const Diagnostic& d) {
  const DiagInfo& kind = info(d.id);
  w.begin_object();
  w.key("code");
  w.value(code_string(d.id));
  w.key("name");
  w.value(flag_name(d.id));
  w.key("group");
  w.value(kind.group);
  w.key("severity");
  w.value(severity_name(d.severity));
  w.key("message");
  w.value(d.message);
  put_range(w, sm, d.range);
  w.key("labels");
  w.begin_array();
  for (const Label& l : d.labels) put_part(w, sm, l.range, "message", l.message, true);
  w.end_array();
  w.key("notes");
  w.begin_array();
  for (const Note& n : d.notes) put_part(w, sm, n.range, "message", n.message, false);
  w.end_array();
  w.key("fixits");
  w.begin_array();
  for (const FixIt& f : d.fixits) put_part(w, sm, f.range, "replacement", f.replacement, true);
  w.end_array();
  w.end_object();
}

}  // namespace

std::string render_json(const source::SourceManager& sm, std::span<const Diagnostic> diagnostics,
                        std::size_t dropped) {
  PrettyWriter w;
  w.reserve(1024 + 1024 * diagnostics.size());
  std::uint64_t errors = 0, warnings = 0;
  w.begin_object();
  w.key("version");
  w.value(std::uint64_t{1});
  w.key("diagnostics");
  w.begin_array();
  for (const Diagnostic& d : diagnostics) {
    errors += d.severity == Severity::kError;
    warnings += d.severity == Severity::kWarning;
    put_diagnostic(w, sm, d);
  }
  w.end_array();
  w.key("summary");
  w.begin_object();
  w.key("errors");
  w.value(errors);
  w.key("warnings");
  w.value(warnings);
  w.key("dropped");
  w.value(std::uint64_t{dropped});
  w.end_object();
  w.end_object();
  return w.take() + '\n';
}

}  // namespace mdesc::diag
