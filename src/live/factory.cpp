// --input / --arm values and the choice among the backends of this build.
#include <fmt/format.h>

#include <cctype>

#include "backends.hpp"

namespace mdesc::live {

#ifndef MDESC_HAVE_ROS
constexpr const char* kNoRos = "this mdesc was built without ROS 1 (see scripts/deps.sh live)";
#endif

bool built_with_spacenav() {
#ifdef MDESC_HAVE_SPACENAV
  return true;
#else
  return false;
#endif
}

bool built_with_ros() {
#ifdef MDESC_HAVE_ROS
  return true;
#else
  return false;
#endif
}

std::optional<InputSpec> parse_input_spec(std::string_view text, std::string& error) {
  InputSpec spec;
  if (text == "spacenav") {
    spec.kind = InputSpec::Kind::kSpacenav;
  } else if (text == "ros") {
    spec.kind = InputSpec::Kind::kRos;
  } else if (text == "keyboard") {
    spec.kind = InputSpec::Kind::kKeyboard;
  } else if (text == "ndjson:-" || text == "ndjson") {
    spec.kind = InputSpec::Kind::kNdjson;
  } else if (text.starts_with("replay:") && text.size() > 7) {
    spec.kind = InputSpec::Kind::kReplay;
    spec.argument = std::string(text.substr(7));
  } else {
    error = fmt::format(
        "unknown input '{}'; expected spacenav, ros, keyboard, ndjson:- or replay:FILE", text);
    return std::nullopt;
  }
  return spec;
}

std::optional<ArmSpec> parse_arm_spec(std::string_view text, std::string& error) {
  ArmSpec spec;
  if (text == "sim") {
    spec.kind = ArmSpec::Kind::kSim;
  } else if (text == "none") {
    spec.kind = ArmSpec::Kind::kNone;
  } else if (text == "ros") {
    spec.kind = ArmSpec::Kind::kRos;
  } else if (text.starts_with("ros:") && text.size() > 4) {
    spec.kind = ArmSpec::Kind::kRos;
    spec.robot = std::string(text.substr(4));
    // The robot name becomes part of topic names: keep it to what ROS allows there.
    for (const char c : spec.robot) {
      if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) {
        error = fmt::format("robot name '{}' may only hold letters, digits and '_'", spec.robot);
        return std::nullopt;
      }
    }
  } else {
    error = fmt::format("unknown arm '{}'; expected sim, ros, ros:ROBOT or none", text);
    return std::nullopt;
  }
  return spec;
}

OpenedInput open_input(const InputSpec& spec, const InputOptions& options) {
  OpenedInput r;
  switch (spec.kind) {
    case InputSpec::Kind::kNdjson:
      r.input = detail::make_ndjson_input(options.stdin_fd, options.stdin_name);
      break;
    case InputSpec::Kind::kKeyboard:
      r.input = detail::make_keyboard_input(options.stdin_fd, options.keyboard, r.error);
      break;
    case InputSpec::Kind::kReplay:
      r.input = detail::make_replay_input(spec.argument, r.error);
      break;
    case InputSpec::Kind::kSpacenav:
#ifdef MDESC_HAVE_SPACENAV
      r.input = detail::make_spacenav_input(options.spacenav, r.error);
#else
      r.error = "this mdesc was built without libspnav (install libspnav-dev and libx11-dev)";
#endif
      break;
    case InputSpec::Kind::kRos:
#ifdef MDESC_HAVE_ROS
      r.input = detail::make_ros_input(options.ros, r.error);
#else
      r.error = kNoRos;
#endif
      break;
  }
  return r;
}

OpenedArm open_arm(const ArmSpec& spec, const ArmOptions& options) {
  OpenedArm r;
  switch (spec.kind) {
    case ArmSpec::Kind::kSim:
      r.arm = make_sim_arm(options.sim);
      break;
    case ArmSpec::Kind::kNone: {
      SimArmOptions none = options.sim;
      none.bounded = false;
      r.arm = make_sim_arm(none);
      break;
    }
    case ArmSpec::Kind::kRos:
#ifdef MDESC_HAVE_ROS
    {
      RosArmOptions ros = options.ros;
      if (!spec.robot.empty()) ros.robot = spec.robot;
      r.arm = detail::make_ros_arm(ros, r.error);
    }
#else
      r.error = kNoRos;
#endif
    break;
  }
  return r;
}

}  // namespace mdesc::live
