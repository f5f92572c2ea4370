#pragma once
// mdesc eval: recognition metrics over labelled traces, side by side for several recognizers
// or parameter combinations, mergeable across runs (docs/evaluation.md).

#include <CLI/CLI.hpp>
#include <optional>
#include <string>
#include <vector>

#include "common.hpp"
#include "session.hpp"

namespace mdesc::cli {

enum class EvalFormat { kText, kJson, kCsv };

struct EvalOptions {
  SessionPaths paths;
  std::vector<std::string> traces;
  RecognizerCli recognizer;
  /// "NAME=v1,v2,..." (one per --param); every combination is one row.
  std::vector<std::string> params;
  std::optional<double> min_accuracy;
  EvalFormat format = EvalFormat::kText;
  std::string plot;
  /// eval --format json outputs to merge (then DOMAIN, WORLD and TRACE are not read).
  std::vector<std::string> merge;
  unsigned jobs = 1;
  ColorMode color = ColorMode::kAuto;
  std::string output;  ///< -o: the result to this file instead of standard output
};

void setup_eval(CLI::App& app, RunState& state);
int run_eval(const EvalOptions& options, Io& io);

}  // namespace mdesc::cli
