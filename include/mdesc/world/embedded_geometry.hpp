#pragma once
// A PDDL problem that carries its own geometry: the geometry JSON (the format of a --geometry
// file: `objects[].attributes`, `manipulator`, `reachability`) written in a comment block
// that opens with a line `; geometry:`, every line of it a comment:
//
//   (define (problem kitchen-study) ...)
//   ; geometry:
//   ; {"objects": [{"name": "sponge1",
//   ;               "attributes": {"axis": {"line": [[0.51, 0.25, 0.02], [0.59, 0.25, 0.02]]}}}],
//   ;  "manipulator": {"name": "jaco", "position": [0.3, 0.0, 0.4], "orientation": [1, 0, 0, 0]}}
//
// The block ends at the first line that is not a comment. PDDL tools read it as a comment;
// mdesc reads it as if it were a geometry file, with its problems reported at their lines and
// columns in the problem file. A --geometry file given as well is read instead.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace mdesc::world {

struct GeometryBlock {
  std::uint32_t opening_line = 0;    ///< 1-based line of `; geometry:`
  std::uint32_t opening_offset = 0;  ///< byte offsets of that line in the text
  std::uint32_t opening_end = 0;
  std::uint32_t first_line = 0;  ///< 1-based line of the first JSON line
  std::uint32_t line_count = 0;  ///< lines of JSON (0: an empty block)
  /// The JSON lines, each with its leading ';'s turned into spaces (so columns stay), joined
  /// by '\n'.
  std::string json;
};

/// Every geometry block of `text`, in file order (more than one is an error for the caller).
std::vector<GeometryBlock> find_geometry_blocks(std::string_view text);

}  // namespace mdesc::world
