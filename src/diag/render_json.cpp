// The JSON renderer. The schema is documented in man/mdesc-lint.1 ("JSON OUTPUT") and is
// stable: fields may be added, never renamed or removed, and "version" changes otherwise.

#include <nlohmann/json.hpp>

#include "mdesc/diag/render.hpp"
#include "render_util.hpp"

namespace mdesc::diag {
namespace {

using Json = nlohmann::ordered_json;

Json position_json(const source::SourceManager& sm, source::FileId file, std::uint32_t offset) {
  detail::Position p = detail::position(sm, file, offset);
  return Json{{"line", p.line}, {"column", p.column}, {"offset", p.offset}};
}

/// Adds "file", "begin" and "end" (null for a range without location).
void put_range(Json& j, const source::SourceManager& sm, source::SourceRange r) {
  if (!r.valid()) {
    j["file"] = nullptr;
    j["begin"] = nullptr;
    j["end"] = nullptr;
    return;
  }
  r = detail::clamp(sm, r);
  j["file"] = sm.name(r.file);
  j["begin"] = position_json(sm, r.file, r.begin);
  j["end"] = position_json(sm, r.file, r.end);
}

Json diagnostic_json(const source::SourceManager& sm, const Diagnostic& d) {
  const DiagInfo& kind = info(d.id);
  Json j;
  j["code"] = code_string(d.id);
  j["name"] = flag_name(d.id);
  j["group"] = kind.group;
  j["severity"] = severity_name(d.severity);
  j["message"] = d.message;
  put_range(j, sm, d.range);
  j["labels"] = Json::array();
  for (const Label& l : d.labels) {
    Json x;
    put_range(x, sm, l.range);
    x["message"] = l.message;
    j["labels"].push_back(std::move(x));
  }
  j["notes"] = Json::array();
  for (const Note& n : d.notes) {
    Json x;
    x["message"] = n.message;
    put_range(x, sm, n.range);
    j["notes"].push_back(std::move(x));
  }
  j["fixits"] = Json::array();
  for (const FixIt& f : d.fixits) {
    Json x;
    put_range(x, sm, f.range);
    x["replacement"] = f.replacement;
    j["fixits"].push_back(std::move(x));
  }
  return j;
}

}  // namespace

std::string render_json(const source::SourceManager& sm, std::span<const Diagnostic> diagnostics,
                        std::size_t dropped) {
  Json doc;
  doc["version"] = 1;
  doc["diagnostics"] = Json::array();
  std::size_t errors = 0, warnings = 0;
  for (const Diagnostic& d : diagnostics) {
    errors += d.severity == Severity::kError;
    warnings += d.severity == Severity::kWarning;
    doc["diagnostics"].push_back(diagnostic_json(sm, d));
  }
  doc["summary"] = Json{{"errors", errors}, {"warnings", warnings}, {"dropped", dropped}};
  // Source text may hold invalid UTF-8; replace such bytes rather than fail.
  return doc.dump(2, ' ', false, Json::error_handler_t::replace) + '\n';
}

}  // namespace mdesc::diag
