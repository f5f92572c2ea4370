#pragma once
// `mdesc ground DOMAIN WORLD`: the grounded actions applicable in the world's state, or with
// --reachable those that can ever become applicable (relaxed reachability).

#include <CLI/CLI.hpp>
#include <string>

#include "common.hpp"

namespace mdesc::cli {

enum class GroundFormat { kText, kJson, kNdjson, kCsv };

struct GroundOptions {
  std::string domain;
  std::string world;
  std::string geometry;  ///< geometry JSON for a PDDL problem world
  bool reachable = false;
  std::string action;  ///< only this action schema
  bool count = false;
  /// Work allowed per action schema (ground::Task::max_work): grounded actions, bindings tried
  /// and quantifier steps. Past it grounding stops with exit 2 instead of exhausting memory.
  std::uint64_t max_actions = 10'000'000;
  GroundFormat format = GroundFormat::kText;
  ColorMode color = ColorMode::kAuto;
  std::string output;  ///< -o: the result to this file instead of standard output
};

void setup_ground(CLI::App& app, RunState& state);
int run_ground(const GroundOptions& options, Io& io);

}  // namespace mdesc::cli
