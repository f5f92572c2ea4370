#include "mdesc/eval/report_output.hpp"

#include <fmt/format.h>

#include <cerrno>
#include <cstring>
#include <fstream>

#include "mdesc/eval/metrics.hpp"

namespace mdesc::eval {

std::string render(const Report& report, ReportFormat format) {
  if (format == ReportFormat::kJson) return render_json(report);
  if (format == ReportFormat::kCsv) return render_csv(report);
  return render_text(report);
}

std::vector<std::pair<std::string, std::string>> plot_files(const Report& r,
                                                            const Timeline* timeline,
                                                            const std::string& plot) {
  std::string stem = plot;
  if (stem.size() > 4 && stem.compare(stem.size() - 4, 4, ".svg") == 0)
    stem.resize(stem.size() - 4);
  std::vector<std::pair<std::string, std::string>> files{
      {plot, confusion_svg(r.totals.front(), "Confusion: " + r.runs.front().label)},
      {stem + "-reliability.svg",
       reliability_svg(r.totals.front(), "Reliability: " + r.runs.front().label)}};
  if (timeline) files.emplace_back(stem + "-timeline.svg", timeline_svg(*timeline));
  return files;
}

std::optional<std::string> below_min_accuracy(const Report& r, double min) {
  const double a = summarize(r.totals.front()).top1_accuracy;
  if (!(a < min)) return std::nullopt;
  return fmt::format("evidence-backed top-1 accuracy {:.4f} of {} is below --min-accuracy {}", a,
                     r.runs.front().label, min);
}

diag::Expected<Report> merge_report_files(const std::vector<std::string>& paths) {
  ReportMerge merge;
  for (const auto& path : paths) {
    std::ifstream in(path, std::ios::binary);
    if (!in)
      return diag::failure(diag::DiagId::FileUnavailable,
                           fmt::format("cannot read '{}': {}", path, std::strerror(errno)));
    auto r = read_report(in);
    if (!r) {
      diag::Diagnostic d = std::move(r).error();
      d.message = fmt::format("{}: {}", path, d.message);
      return d;
    }
    if (auto added = merge.add(std::move(*r), path); !added) return std::move(added).error();
  }
  auto merged = std::move(merge).finish();
  if (!merged) {
    diag::Diagnostic d = std::move(merged).error();
    d.message = "--merge: " + d.message;
    return d;
  }
  return merged;
}

}  // namespace mdesc::eval
