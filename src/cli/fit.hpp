#pragma once
// mdesc fit: fits a recognizer's parameters to labelled traces (eval/fit.hpp) and writes them
// as PARAMS.json for --params.

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "common.hpp"
#include "mdesc/eval/fit.hpp"
#include "session.hpp"

namespace mdesc::cli {

struct FitCliOptions {
  SessionPaths paths;
  std::vector<std::string> inputs;  ///< TRACE... (WORLD may hold the first: world_may_be_a_trace)
  RecognizerCli recognizer;
  eval::FitObjective objective = eval::FitObjective::kLogLoss;
  unsigned folds = 5;
  unsigned jobs = 1;
  std::string output;  ///< PARAMS.json; empty: only the report
  ColorMode color = ColorMode::kAuto;
};

void setup_fit(CLI::App& app, RunState& state);
int run_fit(FitCliOptions options, Io& io);

}  // namespace mdesc::cli
