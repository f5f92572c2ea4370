#pragma once
// Private to the live module: one NDJSON command or trace line, as read by ndjson:- and
// replay:FILE. Both accept trace lines (docs/formats.md) so a recorded trace can be piped in.

#include <Eigen/Core>
#include <optional>
#include <string>
#include <string_view>

#include "mdesc/diag/expected.hpp"
#include "mdesc/live/types.hpp"

namespace mdesc::live::detail {

struct CommandLine {
  enum class Kind : std::uint8_t { kHeader, kCommand, kOther } kind = Kind::kCommand;
  std::optional<double> t;
  std::optional<Eigen::Vector3d> linear, angular;
  std::optional<OperatorEvent> event;
  std::optional<int> version;  ///< mdesc_trace of a header line
  std::optional<double> period;
};

/// Parses one line. Command fields: "linear", "angular" ([3] finite numbers, m/s and rad/s in B)
/// and "event" ("grasp" | "release"); the other trace fields (t, position, orientation, label,
/// commit, objects) are accepted, `t` is returned, the rest ignored; a header line is
/// recognised by "mdesc_trace". Unknown fields are errors (they are usually typos).
/// Fails with MD0900 saying what is wrong ("\"linear\" needs 3 numbers, got 2").
diag::Expected<CommandLine> parse_command_line(std::string_view text);

/// True for a line of only blanks.
bool is_blank(std::string_view line);

}  // namespace mdesc::live::detail
