#pragma once
// The kitchen of domains/kitchen.pddl with a small world, compiled for the recognizer's tests:
// sponge lying flat (horizontal axis), cup and bottle standing (vertical axes).

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "mdesc/diag/diagnostic.hpp"
#include "mdesc/diag/render.hpp"
#include "mdesc/ground/task.hpp"
#include "mdesc/recognize/engine.hpp"
#include "mdesc/recognize/load.hpp"
#include "support/paths.hpp"

namespace mdesc::recognize {

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// A kitchen: sponge lying flat (horizontal axis), cup and bottle standing (vertical axes).
inline const char* kWorld = R"json({
  "domain": "kitchen",
  "objects": [
    {"name": "table1", "type": "table",
     "attributes": {"roi": {"plane": [[0.2, -0.5, 0.0], [0.2, 0.5, 0.0], [0.9, 0.5, 0.0]]}}},
    {"name": "sponge1", "type": "sponge",
     "attributes": {"axis": {"line": [[0.51, 0.25, 0.02], [0.59, 0.25, 0.02]]}}},
    {"name": "bottle1", "type": "bottle",
     "attributes": {"axis": {"line": [[0.6, -0.2, 0.0], [0.6, -0.2, 0.25]]}}},
    {"name": "cup1", "type": "cup",
     "attributes": {"axis": {"line": [[0.45, -0.05, 0.0], [0.45, -0.05, 0.1]]},
                    "top": {"point": [0.45, -0.05, 0.1]},
                    "pouring-frame": {"frame": {"position": [0.45, -0.05, 0.16], "orientation": [0, 0, 0, 1]}}}},
    {"name": "water1", "type": "liquid"},
    {"name": "jaco", "type": "manipulator"}
  ],
  "init": ["(free jaco)", "(on sponge1 table1)", "(on bottle1 table1)", "(on cup1 table1)",
           "(empty cup1)", "(contains bottle1 water1)"],
  "manipulator": {"name": "jaco", "position": [0.3, 0.0, 0.4], "orientation": [0, 0, 0, 1]},
  "reachability": {"sphere": {"center": [0, 0, 0.2755], "min_radius": 0.15, "max_radius": 0.9}}
})json";

/// The kitchen domain in a world, loaded as the commands load it (recognize::load_task).
struct Kitchen {
  explicit Kitchen(const std::string& world_json = kWorld)
      : loaded(load(world_json)), sm(loaded->sm), task(loaded->task), model(loaded->model) {}
  static std::unique_ptr<LoadedTask> load(const std::string& world_json) {
    diag::DiagnosticEngine diags;
    auto r = load_task({"kitchen.pddl", "kitchen.world.json", "",
                        slurp(testing::source_dir() / "domains/kitchen.pddl"), world_json},
                       diags);
    EXPECT_TRUE(r.ok()) << diag::render_text(r.task->sm, diags.diagnostics());
    return std::move(r.task);
  }
  std::unique_ptr<LoadedTask> loaded;
  const source::SourceManager& sm;
  const std::optional<ground::Task>& task;
  const std::optional<MotionModel>& model;

  Engine engine(RecognizerKind k = kDefaultRecognizer) const {
    EngineOptions o;
    o.recognizer = k;
    return Engine(*task, *model, o);
  }
};

/// A sample at time t, at p, moving at v (dt 0.01 s).
inline Sample moving(double t, Eigen::Vector3d p, Eigen::Vector3d v) {
  Sample s;
  s.t = t;
  s.p_WE = p;
  s.v_WE = v;
  s.dt = 0.01;
  return s;
}

}  // namespace mdesc::recognize
