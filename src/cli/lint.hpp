#pragma once
// `mdesc lint DOMAIN [PROBLEM|WORLD]...`: parse and check a domain and, against it, problem
// files and worlds; report diagnostics as text, JSON or SARIF; optionally apply fix-its.

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "common.hpp"

namespace mdesc::cli {

struct LintOptions {
  std::string domain;               ///< path, or "-" for stdin
  std::vector<std::string> inputs;  ///< problems (.pddl) and worlds (.json)
  std::vector<std::string> worlds;  ///< --world, same kinds as `inputs`
  std::string format = "text";      ///< text | json | sarif
  bool fix = false;
  bool werror = false;
  std::vector<std::string> warning_flags;  ///< -W values: no-X, error=X, error
  std::size_t error_limit = 0;             ///< 0: no limit
  ColorMode color = ColorMode::kAuto;
  std::string output;  ///< -o: the JSON or SARIF report to this file
};

void setup_lint(CLI::App& app, RunState& state);
/// Exit codes: 0 clean (warnings allowed), 1 errors found, 2 usage or unreadable input.
int run_lint(const LintOptions& options, Io& io);

}  // namespace mdesc::cli
