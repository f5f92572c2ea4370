// The SARIF 2.1.0 renderer (OASIS Static Analysis Results Interchange Format), for code
// scanning services and editors. One run; rules come from diagnostics.def so that a result's
// ruleIndex points into the full table whatever was reported.

#include <fmt/format.h>

#include <algorithm>
#include <nlohmann/json.hpp>

#include "mdesc/diag/render.hpp"
#include "render_util.hpp"

namespace mdesc::diag {
namespace {

using Json = nlohmann::ordered_json;

constexpr std::string_view kSchema =
    "https://docs.oasis-open.org/sarif/sarif/v2.1.0/os/schemas/sarif-schema-2.1.0.json";
/// What SourceManager calls standard input; it has no URI.
constexpr std::string_view kStdinName = "<stdin>";

/// SARIF's result levels for our severities happen to be spelled the same.
std::string_view level(Severity s) { return severity_name(s); }

/// A relative path stays a relative URI reference; an absolute one becomes file://.
/// Bytes outside the unreserved set and '/' are percent-encoded (RFC 3986).
std::string path_to_uri(std::string_view path) {
  std::string out = !path.empty() && path.front() == '/' ? "file://" : "";
  for (char ch : path) {
    auto c = static_cast<unsigned char>(ch);
    bool keep = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                c == '-' || c == '.' || c == '_' || c == '~' || c == '/';
    out += keep ? std::string(1, ch) : fmt::format("%{:02X}", c);
  }
  return out;
}

Json artifact_location(const source::SourceManager& sm, source::FileId file) {
  const std::string& name = sm.name(file);
  if (name == kStdinName) return Json{{"description", Json{{"text", "standard input"}}}};
  return Json{{"uri", path_to_uri(name)}};
}

/// 1-based column counted in Unicode code points (an invalid byte counts as one).
std::uint32_t code_point_column(const source::SourceManager& sm, source::FileId file,
                                std::uint32_t offset) {
  detail::Position p = detail::position(sm, file, offset);
  std::string_view prefix = sm.text(file).substr(p.offset - (p.column - 1), p.column - 1);
  std::uint32_t column = 1;
  for (std::size_t i = 0; i < prefix.size(); ++column) {
    detail::CodePoint cp = detail::decode_utf8(prefix, i);
    i += cp.length ? cp.length : 1;
  }
  return column;
}

Json region(const source::SourceManager& sm, source::SourceRange r) {
  r = detail::clamp(sm, r);
  detail::Position b = detail::position(sm, r.file, r.begin);
  detail::Position e = detail::position(sm, r.file, r.end);
  return Json{{"startLine", b.line},   {"startColumn", code_point_column(sm, r.file, r.begin)},
              {"endLine", e.line},     {"endColumn", code_point_column(sm, r.file, r.end)},
              {"byteOffset", r.begin}, {"byteLength", r.end - r.begin}};
}

Json physical_location(const source::SourceManager& sm, source::SourceRange r) {
  return Json{{"artifactLocation", artifact_location(sm, r.file)}, {"region", region(sm, r)}};
}

Json rules() {
  Json out = Json::array();
  for (const DiagInfo& d : all_diagnostics()) {
    out.push_back(Json{{"id", code_string(d.id)},
                       {"name", d.name},
                       {"shortDescription", Json{{"text", d.summary}}},
                       {"defaultConfiguration", Json{{"level", level(d.default_severity)}}},
                       {"properties", Json{{"group", d.group}, {"flag", flag_name(d.id)}}}});
  }
  return out;
}

std::size_t rule_index(DiagId id) {
  auto table = all_diagnostics();
  for (std::size_t i = 0; i < table.size(); ++i)
    if (table[i].id == id) return i;
  return 0;  // unreachable: info() already threw for an unknown id
}

/// One fix for the diagnostic, its fix-its grouped into one artifactChange per file.
Json fix(const source::SourceManager& sm, const Diagnostic& d) {
  Json changes = Json::array();
  std::vector<source::FileId> files;
  for (const FixIt& f : d.fixits)
    if (f.range.valid() && std::find(files.begin(), files.end(), f.range.file) == files.end())
      files.push_back(f.range.file);
  std::string description;
  for (source::FileId file : files) {
    Json replacements = Json::array();
    for (const FixIt& f : d.fixits) {
      if (f.range.file != file) continue;
      replacements.push_back(Json{{"deletedRegion", region(sm, f.range)},
                                  {"insertedContent", Json{{"text", f.replacement}}}});
      if (!description.empty()) description += "; ";
      description += detail::edit_words(sm.text(detail::clamp(sm, f.range)), f.replacement, false);
    }
    changes.push_back(Json{{"artifactLocation", artifact_location(sm, file)},
                           {"replacements", std::move(replacements)}});
  }
  return Json{{"description", Json{{"text", description}}},
              {"artifactChanges", std::move(changes)}};
}

Json result(const source::SourceManager& sm, const Diagnostic& d) {
  Json j;
  j["ruleId"] = code_string(d.id);
  j["ruleIndex"] = rule_index(d.id);
  j["level"] = level(d.severity);
  j["message"] = Json{{"text", d.message}};
  if (d.range.valid())
    j["locations"] = Json::array({Json{{"physicalLocation", physical_location(sm, d.range)}}});
  Json related = Json::array();
  Json unlocated_notes = Json::array();
  int next_id = 1;
  auto relate = [&](source::SourceRange r, const std::string& message) {
    related.push_back(Json{{"id", next_id++},
                           {"physicalLocation", physical_location(sm, r)},
                           {"message", Json{{"text", message}}}});
  };
  for (const Label& l : d.labels) {
    if (l.range.valid())
      relate(l.range, l.message);
    else
      unlocated_notes.push_back(l.message);
  }
  for (const Note& n : d.notes) {
    if (n.range.valid())
      relate(n.range, n.message);
    else
      unlocated_notes.push_back(n.message);
  }
  if (!related.empty()) j["relatedLocations"] = std::move(related);
  if (std::any_of(d.fixits.begin(), d.fixits.end(), [](const FixIt& f) { return f.range.valid(); }))
    j["fixes"] = Json::array({fix(sm, d)});
  // SARIF has no place for notes without a location; keep them so nothing is lost.
  if (!unlocated_notes.empty()) j["properties"] = Json{{"notes", std::move(unlocated_notes)}};
  return j;
}

}  // namespace

std::string render_sarif(const source::SourceManager& sm, std::span<const Diagnostic> diagnostics,
                         const SarifOptions& options) {
  Json driver;
  driver["name"] = "mdesc";
  if (!options.tool_version.empty()) driver["version"] = options.tool_version;
  if (!options.information_uri.empty()) driver["informationUri"] = options.information_uri;
  driver["rules"] = rules();
  Json results = Json::array();
  for (const Diagnostic& d : diagnostics) results.push_back(result(sm, d));
  Json run;
  run["tool"] = Json{{"driver", std::move(driver)}};
  run["columnKind"] = "unicodeCodePoints";
  run["results"] = std::move(results);
  Json doc;
  doc["$schema"] = kSchema;
  doc["version"] = "2.1.0";
  doc["runs"] = Json::array({std::move(run)});
  return doc.dump(2, ' ', false, Json::error_handler_t::replace) + '\n';
}

}  // namespace mdesc::diag
