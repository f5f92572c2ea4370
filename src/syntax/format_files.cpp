#include "mdesc/syntax/format_files.hpp"

#include <fmt/format.h>

#include "mdesc/syntax/format.hpp"
#include "mdesc/syntax/parser.hpp"

namespace mdesc::syntax {

FormatFilesResult format_files(const std::vector<std::string>& paths, source::SourceManager& sm) {
  FormatFilesResult result;
  std::vector<source::FileId> ids;
  for (const std::string& path : paths) {
    source::ReadResult r = sm.read_file(path);
    if (!r.ok()) {
      result.unreadable = fmt::format("cannot read '{}': {}", path, r.message);
      return result;
    }
    ids.push_back(r.file);
  }
  diag::DiagnosticEngine engine;
  std::size_t errors_before = 0;
  for (std::size_t k = 0; k < ids.size(); ++k) {
    (void)parse_file(sm, ids[k], engine);
    if (engine.error_count() > errors_before) result.broken.push_back(paths[k]);
    errors_before = engine.error_count();
  }
  if (!result.broken.empty()) {
    for (const diag::Diagnostic& d : engine.diagnostics())
      if (d.severity == diag::Severity::kError) result.errors.push_back(d);
    return result;
  }
  for (std::size_t k = 0; k < ids.size(); ++k) {
    const std::string_view before = sm.text(ids[k]);
    std::string after = format_pddl(before);
    const bool changes = after != before;
    result.files.push_back({paths[k], std::move(after), changes});
  }
  return result;
}

}  // namespace mdesc::syntax
