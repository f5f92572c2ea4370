#pragma once
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "common.hpp"
#include "session.hpp"

namespace mdesc::cli {

enum class ScoreFormat { kText, kNdjson, kCsv };

struct ScoreOptions {
  SessionPaths paths;
  std::vector<std::string> traces;
  RecognizerCli recognizer;
  std::size_t top = 3;  ///< ranked actions per sample; 0 = all feasible
  ScoreFormat format = ScoreFormat::kText;
  bool summary = false;
  std::string plot;  ///< --plot: the probability timeline of the one trace, as SVG
  unsigned jobs = 1;
  ColorMode color = ColorMode::kAuto;
  std::string output;  ///< -o: the result to this file instead of standard output
};

void setup_score(CLI::App& app, RunState& state);
int run_score(const ScoreOptions& options, Io& io);

}  // namespace mdesc::cli
