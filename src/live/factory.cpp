// --input / --arm values and the choice among the backends of this build.
#include <fmt/format.h>

#include <cctype>

#include "backends.hpp"
#include "mdesc/source/enum_names.hpp"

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

namespace {

// The values of --input and --arm. A word ending in ':' takes an argument after it
// (replay:FILE, ros:ROBOT); "ndjson" is another spelling of "ndjson:-".
constexpr auto kInputWords =
    source::enum_names<InputSpec::Kind>({{InputSpec::Kind::kSpacenav, "spacenav"},
                                         {InputSpec::Kind::kRos, "ros"},
                                         {InputSpec::Kind::kKeyboard, "keyboard"},
                                         {InputSpec::Kind::kNdjson, "ndjson:-"},
                                         {InputSpec::Kind::kNdjson, "ndjson"},
                                         {InputSpec::Kind::kReplay, "replay:"}},
                                        "");
constexpr auto kArmWords = source::enum_names<ArmSpec::Kind>({{ArmSpec::Kind::kSim, "sim"},
                                                              {ArmSpec::Kind::kNone, "none"},
                                                              {ArmSpec::Kind::kRos, "ros"},
                                                              {ArmSpec::Kind::kRos, "ros:"}},
                                                             "");

template <typename Kind>
struct SpecWord {
  Kind kind;
  std::string_view argument;  ///< after the ':' of a word that takes one; never empty there
};

// `text` as one of `words`: the whole word, or a word ending in ':' and a non-empty argument.
// Unknown: an error "unknown WHAT 'TEXT'; expected EXPECTED".
template <typename Kind, std::size_t N>
std::optional<SpecWord<Kind>> parse_spec(std::string_view text,
                                         const source::EnumNames<Kind, N>& words,
                                         std::string_view what, std::string_view expected,
                                         std::string& error) {
  for (const auto& w : words.entries) {
    if (!w.name.ends_with(':')) {
      if (text == w.name) return SpecWord<Kind>{w.value, {}};
    } else if (text.starts_with(w.name) && text.size() > w.name.size()) {
      return SpecWord<Kind>{w.value, text.substr(w.name.size())};
    }
  }
  error = fmt::format("unknown {} '{}'; expected {}", what, text, expected);
  return std::nullopt;
}

}  // namespace

std::optional<InputSpec> parse_input_spec(std::string_view text, std::string& error) {
  const auto word = parse_spec(text, kInputWords, "input",
                               "spacenav, ros, keyboard, ndjson:- or replay:FILE", error);
  if (!word) return std::nullopt;
  return InputSpec{word->kind, std::string(word->argument)};
}

std::optional<ArmSpec> parse_arm_spec(std::string_view text, std::string& error) {
  const auto word = parse_spec(text, kArmWords, "arm", "sim, ros, ros:ROBOT or none", error);
  if (!word) return std::nullopt;
  ArmSpec spec{word->kind, std::string(word->argument)};
  // The robot name becomes part of topic names: keep it to what ROS allows there.
  for (const char c : spec.robot) {
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) {
      error = fmt::format("robot name '{}' may only hold letters, digits and '_'", spec.robot);
      return std::nullopt;
    }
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
