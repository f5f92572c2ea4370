#include "command_line.hpp"

#include <fmt/format.h>

#include <cmath>
#include <nlohmann/json.hpp>

namespace mdesc::live::detail {
namespace {

using nlohmann::json;

diag::Diagnostic bad_line(std::string message) {
  return diag::failure(diag::DiagId::BadOptionValue, std::move(message));
}

diag::Status read_vec3(const json& j, std::string_view key, std::optional<Eigen::Vector3d>& out) {
  if (!j.is_array() || j.size() != 3)
    return bad_line(j.is_array() ? fmt::format("\"{}\" needs 3 numbers, got {}", key, j.size())
                                 : fmt::format("\"{}\" must be an array of 3 numbers", key));
  Eigen::Vector3d v;
  for (int i = 0; i < 3; ++i) {
    const json& x = j[static_cast<std::size_t>(i)];
    if (!x.is_number()) return bad_line(fmt::format("\"{}\"[{}] is not a number", key, i));
    v[i] = x.get<double>();
    if (!std::isfinite(v[i])) return bad_line(fmt::format("\"{}\"[{}] is not finite", key, i));
  }
  out = v;
  return {};
}

diag::Status read_number(const json& j, std::string_view key, std::optional<double>& out) {
  if (!j.is_number() || !std::isfinite(j.get<double>()))
    return bad_line(fmt::format("\"{}\" must be a finite number", key));
  out = j.get<double>();
  return {};
}

}  // namespace

bool is_blank(std::string_view line) {
  return line.find_first_not_of(" \t\r") == std::string_view::npos;
}

diag::Expected<CommandLine> parse_command_line(std::string_view text) {
  CommandLine out;
  json j = json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded()) return bad_line("not a JSON value");
  if (!j.is_object()) return bad_line("expected a JSON object");
  if (j.contains("mdesc_trace")) {
    out.kind = CommandLine::Kind::kHeader;
    const json& v = j["mdesc_trace"];
    if (!v.is_number_integer() || v.get<int>() != 1)
      return bad_line("unsupported trace version (\"mdesc_trace\" must be 1)");
    out.version = 1;
    if (j.contains("period"))
      if (auto read = read_number(j["period"], "period", out.period); !read)
        return std::move(read).error();
    return out;
  }
  bool command = false;
  for (const auto& [key, value] : j.items()) {
    diag::Status read;
    if (key == "t") {
      read = read_number(value, key, out.t);
    } else if (key == "linear") {
      read = read_vec3(value, key, out.linear);
      command = true;
    } else if (key == "angular") {
      read = read_vec3(value, key, out.angular);
      command = true;
    } else if (key == "event") {
      out.event = value.is_string() ? parse_operator_event(value.get<std::string>()) : std::nullopt;
      if (!out.event)
        read = bad_line(
            fmt::format("\"event\" must be \"grasp\" or \"release\", got {}", value.dump()));
      command = true;
    } else if (key == "position" || key == "orientation" || key == "label" || key == "commit" ||
               key == "objects") {
      // Trace fields with no meaning for an operator command.
    } else {
      read = bad_line(fmt::format("unknown field \"{}\"", key));
    }
    if (!read) return std::move(read).error();
  }
  out.kind = command ? CommandLine::Kind::kCommand : CommandLine::Kind::kOther;
  return out;
}

}  // namespace mdesc::live::detail
