#pragma once
#include <CLI/CLI.hpp>
#include <optional>
#include <string>
#include <vector>

#include "common.hpp"
#include "session.hpp"

namespace mdesc::cli {

enum class ExplainFormat { kText, kJson };

struct ExplainOptions {
  SessionPaths paths;
  std::string action;
  std::vector<double> linear, angular, position;  ///< 3 values each when given
  std::string trace;
  std::optional<double> at;
  RecognizerCli recognizer;
  ExplainFormat format = ExplainFormat::kText;
  ColorMode color = ColorMode::kAuto;
  std::string output;  ///< -o: the result to this file instead of standard output
};

void setup_explain(CLI::App& app, RunState& state);
int run_explain(const ExplainOptions& options, Io& io);

}  // namespace mdesc::cli
