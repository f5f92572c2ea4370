#pragma once
// What `mdesc eval` makes of a report: the report as text, JSON or CSV, the SVG files of
// --plot, the --min-accuracy verdict, and reports read back from files to merge (--merge).
//
// Example:
// ```
// std::cout << eval::render(report, eval::ReportFormat::kCsv);
// for (const auto& [path, svg] : eval::plot_files(report, nullptr, "confusion.svg")) save(path,
// svg);
// ```

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "mdesc/diag/expected.hpp"
#include "mdesc/eval/plot.hpp"
#include "mdesc/eval/report.hpp"

namespace mdesc::eval {

enum class ReportFormat { kText, kJson, kCsv };

std::string render(const Report& report, ReportFormat format);

/// The files of --plot FILE.svg, as (path, SVG text): FILE.svg the confusion matrix of the
/// first run, FILE-reliability.svg beside it, and FILE-timeline.svg when `timeline` is given
/// (one trace).
std::vector<std::pair<std::string, std::string>> plot_files(const Report& report,
                                                            const Timeline* timeline,
                                                            const std::string& plot);

/// Why the first run's evidence-backed top-1 accuracy is below `min`; nullopt when it is not.
std::optional<std::string> below_min_accuracy(const Report& report, double min);

/// The reports of `paths` (eval --format json outputs) merged; MD0901 (FileUnavailable) for a
/// file that cannot be read, MD0902 (BadDataFile, "PATH: ...") for one that is not a report or
/// does not merge with the others.
diag::Expected<Report> merge_report_files(const std::vector<std::string>& paths);

}  // namespace mdesc::eval
