// eval::render, plot_files, below_min_accuracy and merge_report_files: what `mdesc eval`
// makes of a report.
#include "mdesc/eval/report_output.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "support/files.hpp"

namespace mdesc::eval {
namespace {

namespace fs = std::filesystem;

/// A report of one default run over no traces.
Report empty_report() {
  const auto runs = make_runs("fused", {}, {});
  EXPECT_TRUE(runs && !runs->empty());
  Report r = make_report(*runs);
  EXPECT_TRUE(r.recompute_totals());
  return r;
}

TEST(EvalReportOutput, EachFormatIsItsRenderer) {
  const Report r = empty_report();
  EXPECT_EQ(render(r, ReportFormat::kText), render_text(r));
  EXPECT_EQ(render(r, ReportFormat::kJson), render_json(r));
  EXPECT_EQ(render(r, ReportFormat::kCsv), render_csv(r));
}

TEST(EvalReportOutput, PlotFilesSitBesideTheConfusionMatrix) {
  const Report r = empty_report();
  auto files = plot_files(r, nullptr, "out/conf.svg");
  ASSERT_EQ(files.size(), 2u);
  EXPECT_EQ(files[0].first, "out/conf.svg");
  EXPECT_EQ(files[1].first, "out/conf-reliability.svg");
  EXPECT_NE(files[0].second.find("<svg"), std::string::npos);
  Timeline t;
  files = plot_files(r, &t, "plot");  // no .svg to strip
  ASSERT_EQ(files.size(), 3u);
  EXPECT_EQ(files[1].first, "plot-reliability.svg");
  EXPECT_EQ(files[2].first, "plot-timeline.svg");
}

TEST(EvalReportOutput, MinAccuracyNamesTheRunBelowIt) {
  const Report r = empty_report();
  EXPECT_FALSE(below_min_accuracy(r, 0.0));
  const auto below = below_min_accuracy(r, 0.5);
  ASSERT_TRUE(below);
  EXPECT_EQ(below->rfind("evidence-backed top-1 accuracy 0.0000 of ", 0), 0u) << *below;
  EXPECT_NE(below->find("is below --min-accuracy 0.5"), std::string::npos);
}

TEST(EvalReportOutput, MergeSaysWhichFileIsWrong) {
  const auto missing = merge_report_files({"/nonexistent.json"});
  ASSERT_FALSE(missing);
  EXPECT_EQ(missing.error().id, diag::DiagId::FileUnavailable);
  EXPECT_EQ(missing.error().message, "cannot read '/nonexistent.json': No such file or directory");
  const fs::path bad = fs::temp_directory_path() / ("mdesc-bad-" + std::to_string(::getpid()));
  testing::write_text(bad, "not json");
  const auto not_json = merge_report_files({bad.string()});
  ASSERT_FALSE(not_json);
  EXPECT_EQ(not_json.error().id, diag::DiagId::BadDataFile);
  EXPECT_EQ(not_json.error().message.rfind(bad.string() + ": not JSON: ", 0), 0u)
      << not_json.error().message;
  // Two copies of one report hold the same traces: they do not merge.
  const auto twice = merge_report_files({bad.string(), bad.string()});
  testing::write_text(bad, render_json(empty_report()));
  EXPECT_FALSE(twice);
  const auto same = merge_report_files({bad.string(), bad.string()});
  EXPECT_TRUE(same) << "a report of no traces shares none";
  fs::remove(bad);
}

TEST(EvalReportOutput, OneReportMergesIntoItself) {
  const fs::path a = fs::temp_directory_path() / ("mdesc-a-" + std::to_string(::getpid()));
  testing::write_text(a, render_json(empty_report()));
  const auto merged = merge_report_files({a.string()});
  ASSERT_TRUE(merged) << merged.error().message;
  EXPECT_EQ(render_json(*merged), render_json(empty_report()));
  fs::remove(a);
}

}  // namespace
}  // namespace mdesc::eval
