#pragma once
// SVG plots for `mdesc eval --plot` and `mdesc score --plot`: the confusion matrix, the
// reliability diagram, and for one trace the probability of each action over time with the
// labelled segments shaded and the commits marked. Self-contained SVG 1.1 (no scripts,
// no external fonts), deterministic bytes for the same input.

#include <string>
#include <vector>

#include "mdesc/eval/metrics.hpp"

namespace mdesc::eval {

/// One trace's recognition over time.
struct Timeline {
  std::string title;
  std::vector<double> t;  ///< sample times (s), increasing
  struct Series {
    std::string action;
    std::vector<double> p;  ///< one per sample time; values outside [0,1] are clamped
  };
  std::vector<Series> series;
  struct Segment {
    double start = 0, end = 0;  ///< s
    std::string label;          ///< the labelled action
  };
  std::vector<Segment> segments;
  struct Commit {
    double t = 0;        ///< s
    std::string action;  ///< what was committed; empty: an event that committed nothing
  };
  std::vector<Commit> commits;
};

/// Rows: true action; columns: predicted intention (and "uncertain"); cells shaded by the
/// row-normalised count, with the count written in each non-empty cell.
std::string confusion_svg(const Metrics& m, const std::string& title);

/// Probability of each action over time; labelled segments shaded and named on top, commits
/// drawn as dashed vertical lines (red for an event that committed nothing).
std::string timeline_svg(const Timeline& tl);

/// Reliability diagram of the top probability: per confidence bin, a bar as high as the share
/// of its samples that were top-1 correct, the bin's mean confidence marked, the diagonal of
/// perfect calibration, and the sample count of each bin; the title gets the ECE.
std::string reliability_svg(const Metrics& m, const std::string& title);

/// Escapes &, <, >, " for SVG text and attributes.
std::string xml_escape(const std::string& s);

}  // namespace mdesc::eval
