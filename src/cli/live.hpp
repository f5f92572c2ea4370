#pragma once
// mdesc live: the recognition engine of `score` on the fixed-rate loop of the live module,
// between an operator input (spacenav, ros, ndjson:-, replay:FILE) and an arm (sim, ros, none).
#include <CLI/CLI.hpp>
#include <string>

#include "common.hpp"
#include "mdesc/live/arm.hpp"
#include "mdesc/live/input.hpp"
#include "mdesc/live/loop.hpp"
#include "session.hpp"

namespace mdesc::cli {

enum class LiveFormat { kText, kNdjson };

struct LiveOptions {
  SessionPaths paths;
  RecognizerCli recognizer;
  std::string input = "ndjson:-";
  std::string arm = "sim";
  std::string record;      ///< trace file written every cycle; empty: none
  std::string record_bag;  ///< ROS 1 bag written every cycle (builds with ROS); empty: none
  std::string axis_map = "z,-x,y,rz,-rx,ry";
  LiveFormat format = LiveFormat::kText;
  live::LoopOptions loop;
  live::InputOptions inputs;
  live::ArmOptions arms;
  ColorMode color = ColorMode::kAuto;
  bool stdin_is_tty = false;  ///< set by setup_live; a hint is printed for ndjson:- on a TTY
};

void setup_live(CLI::App& app, RunState& state);
int run_live(const LiveOptions& options, Io& io);

}  // namespace mdesc::cli
