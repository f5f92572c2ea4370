// --input / --arm values and the choice among the backends of this build.
#include <fmt/format.h>

#include <cctype>

#include "backends.hpp"
#include "mdesc/source/enum_names.hpp"

namespace mdesc::live {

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
diag::Expected<SpecWord<Kind>> parse_spec(std::string_view text,
                                          const source::EnumNames<Kind, N>& words,
                                          std::string_view what, std::string_view expected) {
  for (const auto& w : words.entries) {
    if (!w.name.ends_with(':')) {
      if (text == w.name) return SpecWord<Kind>{w.value, {}};
    } else if (text.starts_with(w.name) && text.size() > w.name.size()) {
      return SpecWord<Kind>{w.value, text.substr(w.name.size())};
    }
  }
  return diag::failure(diag::DiagId::BadOptionValue,
                       fmt::format("unknown {} '{}'; expected {}", what, text, expected));
}

#ifndef MDESC_HAVE_ROS
diag::Diagnostic no_ros() {
  return diag::failure(diag::DiagId::DeviceUnavailable,
                       "this mdesc was built without ROS 1 (see scripts/deps.sh live)");
}
#endif

}  // namespace

diag::Expected<InputSpec> parse_input_spec(std::string_view text) {
  auto word =
      parse_spec(text, kInputWords, "input", "spacenav, ros, keyboard, ndjson:- or replay:FILE");
  if (!word) return std::move(word).error();
  return InputSpec{word->kind, std::string(word->argument)};
}

diag::Expected<ArmSpec> parse_arm_spec(std::string_view text) {
  auto word = parse_spec(text, kArmWords, "arm", "sim, ros, ros:ROBOT or none");
  if (!word) return std::move(word).error();
  ArmSpec spec{word->kind, std::string(word->argument)};
  // The robot name becomes part of topic names: keep it to what ROS allows there.
  for (const char c : spec.robot) {
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_'))
      return diag::failure(
          diag::DiagId::BadOptionValue,
          fmt::format("robot name '{}' may only hold letters, digits and '_'", spec.robot));
  }
  return spec;
}

diag::Expected<std::unique_ptr<Input>> open_input(const InputSpec& spec,
                                                  const InputOptions& options) {
  switch (spec.kind) {
    case InputSpec::Kind::kNdjson:
      return detail::make_ndjson_input(options.stdin_fd, options.stdin_name);
    case InputSpec::Kind::kKeyboard:
      return detail::make_keyboard_input(options.stdin_fd, options.keyboard);
    case InputSpec::Kind::kReplay:
      return detail::make_replay_input(spec.argument);
    case InputSpec::Kind::kSpacenav:
#ifdef MDESC_HAVE_SPACENAV
      return detail::make_spacenav_input(options.spacenav);
#else
      return diag::failure(
          diag::DiagId::DeviceUnavailable,
          "this mdesc was built without libspnav (install libspnav-dev and libx11-dev)");
#endif
    case InputSpec::Kind::kRos:
#ifdef MDESC_HAVE_ROS
      return detail::make_ros_input(options.ros);
#else
      return no_ros();
#endif
  }
  return diag::failure(diag::DiagId::BadOptionValue, "unknown input");
}

diag::Expected<std::unique_ptr<Arm>> open_arm(const ArmSpec& spec, const ArmOptions& options) {
  switch (spec.kind) {
    case ArmSpec::Kind::kSim:
      return make_sim_arm(options.sim);
    case ArmSpec::Kind::kNone: {
      SimArmOptions none = options.sim;
      none.bounded = false;
      return make_sim_arm(none);
    }
    case ArmSpec::Kind::kRos: {
#ifdef MDESC_HAVE_ROS
      RosArmOptions ros = options.ros;
      if (!spec.robot.empty()) ros.robot = spec.robot;
      return detail::make_ros_arm(ros);
#else
      return no_ros();
#endif
    }
  }
  return diag::failure(diag::DiagId::BadOptionValue, "unknown arm");
}

}  // namespace mdesc::live
