#include "command_line.hpp"

#include <fmt/format.h>

#include <cmath>
#include <nlohmann/json.hpp>

namespace mdesc::live::detail {
namespace {

using nlohmann::json;

bool read_vec3(const json& j, std::string_view key, std::optional<Eigen::Vector3d>& out,
               std::string& error) {
  if (!j.is_array() || j.size() != 3) {
    error = j.is_array() ? fmt::format("\"{}\" needs 3 numbers, got {}", key, j.size())
                         : fmt::format("\"{}\" must be an array of 3 numbers", key);
    return false;
  }
  Eigen::Vector3d v;
  for (int i = 0; i < 3; ++i) {
    const json& x = j[static_cast<std::size_t>(i)];
    if (!x.is_number()) {
      error = fmt::format("\"{}\"[{}] is not a number", key, i);
      return false;
    }
    v[i] = x.get<double>();
    if (!std::isfinite(v[i])) {
      error = fmt::format("\"{}\"[{}] is not finite", key, i);
      return false;
    }
  }
  out = v;
  return true;
}

bool read_number(const json& j, std::string_view key, std::optional<double>& out,
                 std::string& error) {
  if (!j.is_number() || !std::isfinite(j.get<double>())) {
    error = fmt::format("\"{}\" must be a finite number", key);
    return false;
  }
  out = j.get<double>();
  return true;
}

}  // namespace

bool is_blank(std::string_view line) {
  return line.find_first_not_of(" \t\r") == std::string_view::npos;
}

bool parse_command_line(std::string_view text, CommandLine& out, std::string& error) {
  out = CommandLine{};
  json j = json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded()) {
    error = "not a JSON value";
    return false;
  }
  if (!j.is_object()) {
    error = "expected a JSON object";
    return false;
  }
  if (j.contains("mdesc_trace")) {
    out.kind = CommandLine::Kind::kHeader;
    const json& v = j["mdesc_trace"];
    if (!v.is_number_integer() || v.get<int>() != 1) {
      error = "unsupported trace version (\"mdesc_trace\" must be 1)";
      return false;
    }
    out.version = 1;
    if (j.contains("period") && !read_number(j["period"], "period", out.period, error)) {
      return false;
    }
    return true;
  }
  bool command = false;
  for (const auto& [key, value] : j.items()) {
    if (key == "t") {
      if (!read_number(value, key, out.t, error)) return false;
    } else if (key == "linear") {
      if (!read_vec3(value, key, out.linear, error)) return false;
      command = true;
    } else if (key == "angular") {
      if (!read_vec3(value, key, out.angular, error)) return false;
      command = true;
    } else if (key == "event") {
      const auto e =
          value.is_string() ? parse_operator_event(value.get<std::string>()) : std::nullopt;
      if (!e) {
        error = fmt::format("\"event\" must be \"grasp\" or \"release\", got {}", value.dump());
        return false;
      }
      out.event = e;
      command = true;
    } else if (key == "position" || key == "orientation" || key == "label" || key == "commit" ||
               key == "objects") {
      // Trace fields with no meaning for an operator command.
    } else {
      error = fmt::format("unknown field \"{}\"", key);
      return false;
    }
  }
  out.kind = command ? CommandLine::Kind::kCommand : CommandLine::Kind::kOther;
  return true;
}

}  // namespace mdesc::live::detail
