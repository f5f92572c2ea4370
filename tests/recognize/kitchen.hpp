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
#include "mdesc/ground/task.hpp"
#include "mdesc/recognize/engine.hpp"
#include "mdesc/syntax/parser.hpp"
#include "mdesc/world/world.hpp"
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

struct Kitchen {
  source::SourceManager sm;
  diag::DiagnosticEngine diags;
  syntax::ParsedFile parsed;
  std::unique_ptr<world::DomainSymbols> symbols;
  std::optional<world::World> world;
  std::optional<ground::Task> task;
  std::optional<MotionModel> model;

  explicit Kitchen(const std::string& world_json = kWorld) {
    auto d = sm.add_buffer("kitchen.pddl", slurp(testing::source_dir() / "domains/kitchen.pddl"));
    parsed = syntax::parse_file(sm, d, diags);
    auto w = sm.add_buffer("kitchen.world.json", world_json);
    std::vector<world::WorldIssue> issues;
    world = world::read_world_json(sm, w, issues);
    symbols = std::make_unique<world::DomainSymbols>(*parsed.domain);
    world::validate_world(*symbols, *world, issues);
    EXPECT_FALSE(world::has_errors(issues));
    task = ground::compile_task(*symbols, *world, diags);
    EXPECT_FALSE(diags.has_errors());
    model = MotionModel::build(*parsed.domain, *task);
  }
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
