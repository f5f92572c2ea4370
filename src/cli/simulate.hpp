#pragma once
// mdesc simulate: a seeded synthetic SpaceMouse operator writing a labelled NDJSON trace.

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "common.hpp"
#include "mdesc/eval/simulate.hpp"
#include "session.hpp"

namespace mdesc::cli {

struct SimulateOptions {
  SessionPaths paths;
  std::vector<std::string> actions;  ///< "pick sponge1 table1 jaco", in order
  std::vector<std::string> styles;   ///< the k-th applies to the k-th action; missing: auto
  std::uint64_t seed = 1;
  std::uint64_t max_samples = eval::SimulationSpec::kDefaultMaxSamples;
  eval::OperatorModel op;
  std::string output;  ///< empty or "-": standard output
  ColorMode color = ColorMode::kAuto;
};

void setup_simulate(CLI::App& app, RunState& state);
int run_simulate(const SimulateOptions& options, Io& io);

}  // namespace mdesc::cli
