#include "mdesc/eval/plot.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "mdesc/source/enum_names.hpp"

namespace mdesc::eval {
namespace {

// A qualitative palette (colour-blind friendly, Okabe-Ito order).
constexpr const char* kPalette[] = {"#0072B2", "#D55E00", "#009E73", "#CC79A7",
                                    "#E69F00", "#56B4E9", "#F0E442", "#000000"};

double clamp01(double v) { return std::isfinite(v) ? std::clamp(v, 0.0, 1.0) : 0.0; }

std::string header(int w, int h) {
  return fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0}\" height=\"{1}\" "
      "viewBox=\"0 0 {0} {1}\" font-family=\"DejaVu Sans, Arial, sans-serif\" font-size=\"12\">\n"
      "<rect width=\"{0}\" height=\"{1}\" fill=\"white\"/>\n",
      w, h);
}

// Text width estimate for layout (average glyph ~0.6 em at 12 px).
int text_width(const std::string& s, double px = 12) {
  return static_cast<int>(std::ceil(static_cast<double>(s.size()) * px * 0.6));
}

// The characters that stand as entities in XML text and attribute values.
constexpr auto kXmlEntities =
    source::enum_names<char>({{'&', "&amp;"}, {'<', "&lt;"}, {'>', "&gt;"}, {'"', "&quot;"}}, "");

}  // namespace

std::string xml_escape(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (char c : s) {
    if (const std::string_view entity = kXmlEntities.name_of(c); !entity.empty()) {
      out += entity;
    } else if (static_cast<unsigned char>(c) >= 0x20 || c == '\t' || c == '\n') {
      out += c;  // other control bytes are not allowed in XML 1.0 text: dropped
    }
  }
  return out;
}

std::string confusion_svg(const Metrics& m, const std::string& title) {
  std::vector<std::string> rows;
  std::set<std::string> cols_set;
  for (const auto& [truth, row] : m.confusion) {
    rows.push_back(truth);
    for (const auto& [pred, n] : row) cols_set.insert(pred);
  }
  for (const auto& r : rows) cols_set.insert(r);  // square where possible
  std::vector<std::string> cols;
  for (const auto& c : cols_set)
    if (c != "uncertain") cols.push_back(c);
  if (cols_set.count("uncertain")) cols.push_back("uncertain");

  const int cell = 44;
  int label_w = 80;
  for (const auto& r : rows) label_w = std::max(label_w, text_width(r) + 16);
  int col_label_h = 80;
  for (const auto& c : cols)
    col_label_h = std::max(col_label_h, static_cast<int>(text_width(c) * 0.71) + 24);
  const int top = 40 + col_label_h;
  const std::string footer =
      "rows: labelled action; columns: recognized intention (shade: share of the row)";
  // Rotated column labels reach right of their column by about 0.71 of their length.
  int col_overhang = 0;
  for (const auto& c : cols)
    col_overhang = std::max(col_overhang, static_cast<int>(text_width(c) * 0.71));
  const int w = std::max(label_w + cell * static_cast<int>(cols.size()) + col_overhang + 20,
                         text_width(footer) + 30);
  const int h = top + cell * static_cast<int>(rows.size()) + 50;

  std::string svg = header(w, h);
  svg += fmt::format("<text x=\"{}\" y=\"22\" font-size=\"15\" font-weight=\"bold\">{}</text>\n",
                     10, xml_escape(title));
  // Column labels, rotated -45 degrees.
  for (std::size_t j = 0; j < cols.size(); ++j) {
    const int x = label_w + static_cast<int>(j) * cell + cell / 2;
    svg += fmt::format("<text x=\"{0}\" y=\"{1}\" transform=\"rotate(-45 {0} {1})\">{2}</text>\n",
                       x, top - 6, xml_escape(cols[j]));
  }
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const auto& row = m.confusion.at(rows[i]);
    std::uint64_t total = 0;
    for (const auto& [p, n] : row) total += n;
    const int y = top + static_cast<int>(i) * cell;
    svg += fmt::format("<text x=\"{}\" y=\"{}\" text-anchor=\"end\">{}</text>\n", label_w - 8,
                       y + cell / 2 + 4, xml_escape(rows[i]));
    for (std::size_t j = 0; j < cols.size(); ++j) {
      auto it = row.find(cols[j]);
      const std::uint64_t n = it == row.end() ? 0 : it->second;
      const double frac = total ? static_cast<double>(n) / static_cast<double>(total) : 0.0;
      // White (0) to dark blue (1).
      const int r = static_cast<int>(std::lround(255 - frac * (255 - 8)));
      const int g = static_cast<int>(std::lround(255 - frac * (255 - 48)));
      const int b = static_cast<int>(std::lround(255 - frac * (255 - 107)));
      const int x = label_w + static_cast<int>(j) * cell;
      svg += fmt::format(
          "<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"#{:02x}{:02x}{:02x}\" "
          "stroke=\"#999\" stroke-width=\"0.5\"/>\n",
          x, y, cell, cell, r, g, b);
      if (n)
        svg += fmt::format("<text x=\"{}\" y=\"{}\" text-anchor=\"middle\" fill=\"{}\">{}</text>\n",
                           x + cell / 2, y + cell / 2 + 4, frac > 0.5 ? "white" : "black", n);
    }
  }
  const int by = top + cell * static_cast<int>(rows.size());
  svg += fmt::format("<text x=\"{}\" y=\"{}\" fill=\"#444\">{}</text>\n", 10, by + 30, footer);
  svg += "</svg>\n";
  return svg;
}

std::string timeline_svg(const Timeline& tl) {
  const int plot_w = 760, plot_h = 260, left = 56, top = 56;
  int legend_h = 18 * static_cast<int>(tl.series.size()) + 10;
  const int w = left + plot_w + 24;
  const int h = top + plot_h + 50 + legend_h;
  const double t0 = tl.t.empty() ? 0.0 : tl.t.front();
  double t1 = tl.t.empty() ? 1.0 : tl.t.back();
  for (const auto& s : tl.segments) t1 = std::max(t1, s.end);
  if (!(t1 > t0)) t1 = t0 + 1.0;
  auto X = [&](double t) { return left + (t - t0) / (t1 - t0) * plot_w; };
  auto Y = [&](double p) { return top + (1.0 - clamp01(p)) * plot_h; };

  std::string svg = header(w, h);
  svg += fmt::format("<text x=\"10\" y=\"22\" font-size=\"15\" font-weight=\"bold\">{}</text>\n",
                     xml_escape(tl.title));
  // Labelled segments: alternating shades, label on top.
  for (std::size_t k = 0; k < tl.segments.size(); ++k) {
    const auto& s = tl.segments[k];
    const double x0 = X(std::max(s.start, t0)), x1 = X(std::min(s.end, t1));
    if (!(x1 > x0)) continue;
    svg += fmt::format("<rect x=\"{:.1f}\" y=\"{}\" width=\"{:.1f}\" height=\"{}\" fill=\"{}\"/>\n",
                       x0, top, x1 - x0, plot_h, k % 2 ? "#eeeeee" : "#e0e8f0");
    svg += fmt::format(
        "<text x=\"{:.1f}\" y=\"{}\" text-anchor=\"middle\" font-size=\"11\" "
        "fill=\"#333\">{}</text>\n",
        (x0 + x1) / 2, top - 6, xml_escape(s.label));
  }
  // Axes and grid.
  for (int q = 0; q <= 4; ++q) {
    const double p = q / 4.0;
    svg += fmt::format(
        "<line x1=\"{}\" y1=\"{:.1f}\" x2=\"{}\" y2=\"{:.1f}\" stroke=\"#ccc\" "
        "stroke-width=\"0.5\"/>\n"
        "<text x=\"{}\" y=\"{:.1f}\" text-anchor=\"end\" font-size=\"11\">{:.2f}</text>\n",
        left, Y(p), left + plot_w, Y(p), left - 6, Y(p) + 4, p);
  }
  const double span = t1 - t0;
  const double raw = span / 8;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  double step = mag;
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * mag >= raw) {
      step = m * mag;
      break;
    }
  for (double t = std::ceil(t0 / step) * step; t <= t1 + 1e-9; t += step)
    svg += fmt::format(
        "<text x=\"{:.1f}\" y=\"{}\" text-anchor=\"middle\" font-size=\"11\">{:g}</text>\n", X(t),
        top + plot_h + 16, std::round(t / step) * step);
  svg += fmt::format(
      "<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"none\" stroke=\"#333\"/>\n"
      "<text x=\"{}\" y=\"{}\" text-anchor=\"middle\">time (s)</text>\n"
      "<text x=\"16\" y=\"{}\" transform=\"rotate(-90 16 {})\" "
      "text-anchor=\"middle\">P(action)</text>\n",
      left, top, plot_w, plot_h, left + plot_w / 2, top + plot_h + 34, top + plot_h / 2,
      top + plot_h / 2);
  // Commits: under the series, with the action as a tooltip (the plot stays readable when
  // commits are close together).
  for (const auto& c : tl.commits) {
    if (c.t < t0 || c.t > t1) continue;
    svg += fmt::format(
        "<line x1=\"{0:.1f}\" y1=\"{1}\" x2=\"{0:.1f}\" y2=\"{2}\" stroke=\"{3}\" "
        "stroke-width=\"1.2\" stroke-dasharray=\"4 3\"><title>{4}</title></line>\n",
        X(c.t), top, top + plot_h, c.action.empty() ? "#d00000" : "#555555",
        xml_escape(c.action.empty() ? std::string("nothing committed (uncertain)")
                                    : "commit " + c.action));
  }
  // Series.
  for (std::size_t k = 0; k < tl.series.size(); ++k) {
    const auto& s = tl.series[k];
    const char* colour = kPalette[k % std::size(kPalette)];
    std::string pts;
    const std::size_t n = std::min(s.p.size(), tl.t.size());
    for (std::size_t i = 0; i < n; ++i)
      pts += fmt::format("{}{:.1f},{:.1f}", i ? " " : "", X(tl.t[i]), Y(s.p[i]));
    if (n)
      svg += fmt::format(
          "<polyline points=\"{}\" fill=\"none\" stroke=\"{}\" stroke-width=\"1.6\"/>\n", pts,
          colour);
    const int ly = top + plot_h + 50 + 18 * static_cast<int>(k);
    svg += fmt::format(
        "<line x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\" stroke=\"{}\" stroke-width=\"3\"/>\n"
        "<text x=\"{}\" y=\"{}\">{}</text>\n",
        left, ly - 4, left + 24, ly - 4, colour, left + 32, ly, xml_escape(s.action));
  }
  svg += "</svg>\n";
  return svg;
}

std::string reliability_svg(const Metrics& m, const std::string& title) {
  const int side = 320, left = 60, top = 64;
  const std::string footer =
      "bars: share top-1 correct per confidence bin; red: the bin's mean confidence;";
  const std::string footer2 = "dashed: perfect calibration; above the bars: samples per bin";
  const int w = std::max(left + side + 30, text_width(footer) + 30);
  const int h = top + side + 90;
  auto X = [&](double c) { return left + clamp01(c) * side; };
  auto Y = [&](double a) { return top + (1.0 - clamp01(a)) * side; };
  std::string svg = header(w, h);
  svg += fmt::format(
      "<text x=\"10\" y=\"22\" font-size=\"15\" font-weight=\"bold\">{}</text>\n",
      xml_escape(fmt::format("{} (ECE {:.3f})", title, expected_calibration_error(m.calibration))));
  for (int q = 0; q <= 5; ++q) {
    const double v = q / 5.0;
    svg += fmt::format(
        "<line x1=\"{0}\" y1=\"{1:.1f}\" x2=\"{2}\" y2=\"{1:.1f}\" stroke=\"#ccc\" "
        "stroke-width=\"0.5\"/>\n"
        "<text x=\"{3}\" y=\"{4:.1f}\" text-anchor=\"end\" font-size=\"11\">{5:.1f}</text>\n"
        "<text x=\"{6:.1f}\" y=\"{7}\" text-anchor=\"middle\" font-size=\"11\">{5:.1f}</text>\n",
        left, Y(v), left + side, left - 6, Y(v) + 4, v, X(v), top + side + 16);
  }
  const double bin_w = static_cast<double>(side) / static_cast<double>(kCalibrationBins);
  for (std::size_t b = 0; b < kCalibrationBins; ++b) {
    const CalibrationBin& bin = m.calibration[b];
    const double x = left + static_cast<double>(b) * bin_w;
    svg += fmt::format(
        "<text x=\"{:.1f}\" y=\"{}\" text-anchor=\"middle\" font-size=\"10\" "
        "fill=\"#444\">{}</text>\n",
        x + bin_w / 2, top - 6, bin.count);
    if (!bin.count) continue;
    const double n = static_cast<double>(bin.count);
    const double accuracy = static_cast<double>(bin.correct) / n;
    const double confidence = bin.sum_confidence / n;
    svg += fmt::format(
        "<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"{:.1f}\" fill=\"#0072B2\" "
        "fill-opacity=\"0.75\" stroke=\"#004b75\" stroke-width=\"0.5\"/>\n",
        x + 1, Y(accuracy), bin_w - 2, Y(0) - Y(accuracy));
    svg += fmt::format(
        "<line x1=\"{:.1f}\" y1=\"{:.1f}\" x2=\"{:.1f}\" y2=\"{:.1f}\" stroke=\"#D55E00\" "
        "stroke-width=\"2\"/>\n",
        x + 1, Y(confidence), x + bin_w - 1, Y(confidence));
  }
  svg += fmt::format(
      "<line x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\" stroke=\"#333\" stroke-dasharray=\"5 4\"/>\n"
      "<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"none\" stroke=\"#333\"/>\n"
      "<text x=\"{}\" y=\"{}\" text-anchor=\"middle\">confidence (p of the top action)</text>\n"
      "<text x=\"16\" y=\"{}\" transform=\"rotate(-90 16 {})\" text-anchor=\"middle\">top-1 "
      "accuracy</text>\n",
      left, top + side, left + side, top, left, top, side, side, left + side / 2, top + side + 34,
      top + side / 2, top + side / 2);
  svg += fmt::format("<text x=\"10\" y=\"{}\" fill=\"#444\">{}</text>\n", top + side + 60, footer);
  svg += fmt::format("<text x=\"10\" y=\"{}\" fill=\"#444\">{}</text>\n", top + side + 76, footer2);
  svg += "</svg>\n";
  return svg;
}

}  // namespace mdesc::eval
