#include "mdesc/recognize/starter.hpp"

#include <fmt/format.h>

namespace mdesc::recognize {
namespace {

// The world and trace formats have no comment field (`mdesc schema world`: no additional
// properties), so the domain's header comment says what to change in all three files.
constexpr const char* kDomain =
    R"pddl(; A starter motion-descriptor domain, written by `mdesc init`: one arm moves blocks between
; surfaces. Change it to your task:
;   - the types, predicates and actions below (keep one :motion per action: the descriptors
;     say how the arm moves while it does the action; `man mdesc-descriptors` lists them);
;   - starter.world.json: the objects (one per name the actions can take), their attributes
;     (a line for each block's axis, a plane for each surface's region), the facts in "init"
;     and where the arm is;
;   - starter.trace.ndjson: a recorded arm motion, one sample a line ("t", "position",
;     "linear"; "label" says which action was meant, for `mdesc eval`).
; Then `mdesc lint starter.pddl starter.world.json` and
; `mdesc score starter.pddl starter.world.json starter.trace.ndjson`.
(define (domain starter)
  (:requirements :strips :typing :negative-preconditions :motion-descriptors)

  (:types block surface manipulator - object)

  (:predicates (free ?m - manipulator)
               (holding ?b - block ?m - manipulator)
               (on ?b - block ?s - surface))

  (:attributes (axis ?b - block) - line
               (roi ?s - surface) - plane)

  ; Grasp a block standing on a surface: approach across its axis, toward it.
  (:action pick
    :parameters (?b - block ?s - surface ?m - manipulator)
    :precondition (and (free ?m) (on ?b ?s))
    :effect (and (holding ?b ?m) (not (on ?b ?s)) (not (free ?m)))
    :motion (and (perpendicular-to ?b axis) (direction-of ?b axis)))

  ; Put the held block down: straight down onto the surface's region.
  (:action place
    :parameters (?b - block ?s - surface ?m - manipulator)
    :precondition (holding ?b ?m)
    :effect (and (on ?b ?s) (free ?m) (not (holding ?b ?m)))
    :motion (and (perpendicular-to ?s roi) (direction-of ?s roi))))
)pddl";

constexpr const char* kWorld = R"json({
  "domain": "starter",
  "frame": "base_link",
  "objects": [
    {"name": "table1", "type": "surface",
     "attributes": {"roi": {"plane": [[0.20, -0.50, 0.00], [0.20, 0.50, 0.00], [0.90, 0.50, 0.00]]}}},
    {"name": "block1", "type": "block",
     "attributes": {"axis": {"line": [[0.50, 0.00, 0.00], [0.50, 0.00, 0.10]]}}},
    {"name": "arm", "type": "manipulator"}
  ],
  "init": ["(free arm)", "(on block1 table1)"],
  "manipulator": {"name": "arm", "position": [0.30, 0.00, 0.40], "orientation": [0, 0, 0, 1]},
  "reachability": {"sphere": {"center": [0.00, 0.00, 0.20], "min_radius": 0.10, "max_radius": 0.90}}
}
)json";

/// A short approach from the start pose toward block1: the pick the world allows.
std::string starter_trace() {
  std::string out = R"({"mdesc_trace":1,"world":"starter.world.json","period":0.1})"
                    "\n";
  const double from[3] = {0.30, 0.00, 0.40}, to[3] = {0.50, 0.00, 0.10};
  constexpr int kSamples = 10;
  for (int k = 0; k < kSamples; ++k) {
    const double f = static_cast<double>(k) / kSamples;
    double p[3], v[3];
    for (int a = 0; a < 3; ++a) {
      p[a] = from[a] + f * (to[a] - from[a]);
      v[a] = (to[a] - from[a]) / (kSamples * 0.1);
    }
    out += fmt::format(
        R"({{"t":{:.1f},"position":[{:.3f},{:.3f},{:.3f}],"linear":[{:.3f},{:.3f},{:.3f}])",
        k * 0.1, p[0], p[1], p[2], v[0], v[1], v[2]);
    out += k == 0 ? R"(,"label":"pick block1 table1 arm"})"
                    "\n"
                  : "}\n";
  }
  return out;
}

}  // namespace

std::vector<StarterFile> starter_files() {
  return {{"starter.pddl", kDomain},
          {"starter.world.json", kWorld},
          {"starter.trace.ndjson", starter_trace()}};
}

}  // namespace mdesc::recognize
