#include "mdesc/eval/plot.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <regex>

namespace mdesc::eval {
namespace {

std::size_t count(const std::string& s, const std::string& what) {
  std::size_t n = 0;
  for (auto p = s.find(what); p != std::string::npos; p = s.find(what, p + 1)) ++n;
  return n;
}

Metrics sample_metrics() {
  Metrics m;
  m.confusion["pick cup1 table1 jaco"]["pick sponge1 table1 jaco"] = 7;
  m.confusion["pick cup1 table1 jaco"]["pick cup1 table1 jaco"] = 3;
  m.confusion["pick sponge1 table1 jaco"]["pick sponge1 table1 jaco"] = 9;
  m.confusion["pick sponge1 table1 jaco"]["uncertain"] = 2;
  return m;
}

TEST(Plot, ConfusionMatrixHasOneCellPerPairAndCounts) {
  std::string svg = confusion_svg(sample_metrics(), "kitchen <bayes>");
  EXPECT_EQ(svg.rfind("<svg ", 0), 0u);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
  // 2 rows x 3 columns (two actions + uncertain), plus the background.
  EXPECT_EQ(count(svg, "<rect "), 2u * 3u + 1u);
  EXPECT_NE(svg.find(">7</text>"), std::string::npos);
  EXPECT_NE(svg.find(">9</text>"), std::string::npos);
  EXPECT_NE(svg.find("kitchen &lt;bayes&gt;"), std::string::npos);     // escaped
  EXPECT_EQ(svg, confusion_svg(sample_metrics(), "kitchen <bayes>"));  // deterministic
}

TEST(Plot, TimelineDrawsSeriesAndSegmentsWithoutNaN) {
  Timeline tl;
  tl.title = "pick-sponge";
  for (int i = 0; i <= 100; ++i) tl.t.push_back(i * 0.02);
  Timeline::Series a{"pick sponge1 table1 jaco", {}}, b{"pick cup1 table1 jaco", {}};
  for (std::size_t i = 0; i < tl.t.size(); ++i) {
    double p = 1 / (1 + std::exp(-(tl.t[i] - 1) * 5));
    a.p.push_back(p);
    b.p.push_back(i == 50 ? NAN : 1 - p);  // a NaN must not reach the SVG
  }
  tl.series = {a, b};
  tl.segments = {{0, 1.2, "pick sponge1 table1 jaco"}, {1.2, 2, "place sponge1 table1 jaco"}};
  std::string svg = timeline_svg(tl);
  EXPECT_EQ(count(svg, "<polyline "), 2u);
  EXPECT_EQ(svg.find("nan"), std::string::npos);
  EXPECT_EQ(svg.find("inf"), std::string::npos);
  EXPECT_NE(svg.find("place sponge1 table1 jaco"), std::string::npos);
  if (const char* out = std::getenv("MDESC_PLOT_OUT")) {
    std::ofstream(std::string(out) + "/timeline.svg") << svg;
    std::ofstream(std::string(out) + "/confusion.svg")
        << confusion_svg(sample_metrics(), "kitchen");
  }
}

TEST(Plot, TimelineMarksCommitsAndUnresolvedEvents) {
  Timeline tl;
  tl.t = {0, 1, 2};
  tl.series = {{"pick sponge1 table1 jaco", {0.2, 0.6, 0.9}}};
  tl.commits = {{1.5, "pick sponge1 table1 jaco"}, {2, ""}};
  std::string svg = timeline_svg(tl);
  EXPECT_EQ(count(svg, "stroke-dasharray"), 2u);
  EXPECT_NE(svg.find("<title>commit pick sponge1 table1 jaco</title>"), std::string::npos);
  EXPECT_NE(svg.find("nothing committed"), std::string::npos);
  EXPECT_EQ(svg, timeline_svg(tl));
}

TEST(Plot, ReliabilityDiagramHasABarPerNonEmptyBinAndTheEce) {
  Metrics m;
  m.calibration[9] = {10, 9.5, 5};  // over-confident
  m.calibration[3] = {4, 1.4, 1};
  std::string svg = reliability_svg(m, "bayes <x>");
  EXPECT_EQ(svg.rfind("<svg ", 0), 0u);
  // Background, two bars, the plot frame.
  EXPECT_EQ(count(svg, "<rect "), 4u);
  EXPECT_NE(svg.find("bayes &lt;x&gt; (ECE 0.350)"), std::string::npos) << svg;  // (4.5 + 0.4) / 14
  EXPECT_NE(svg.find(">10</text>"), std::string::npos);
  EXPECT_EQ(svg.find("nan"), std::string::npos);
  EXPECT_EQ(svg, reliability_svg(m, "bayes <x>"));
  if (const char* out = std::getenv("MDESC_PLOT_OUT"))
    std::ofstream(std::string(out) + "/reliability.svg") << svg;
}

TEST(Plot, EmptyInputsStillGiveValidSvg) {
  EXPECT_NE(confusion_svg(Metrics{}, "").find("</svg>"), std::string::npos);
  EXPECT_NE(reliability_svg(Metrics{}, "").find("</svg>"), std::string::npos);
  std::string svg = timeline_svg(Timeline{});
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
  EXPECT_EQ(svg.find("nan"), std::string::npos);
}

}  // namespace
}  // namespace mdesc::eval
