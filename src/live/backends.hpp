#pragma once
// Private factories of the live module's inputs and arms (factory.cpp picks among them). Each
// fails as open_input / open_arm say (input.hpp, arm.hpp).
#include <memory>
#include <string>

#include "mdesc/live/arm.hpp"
#include "mdesc/live/input.hpp"

namespace mdesc::live::detail {

std::unique_ptr<Input> make_ndjson_input(int fd, std::string name);
/// The terminal: `stdin_fd` when it is one, else /dev/tty; switched to raw mode until destroyed.
diag::Expected<std::unique_ptr<Input>> make_keyboard_input(int stdin_fd,
                                                           const KeyboardOptions& options);
diag::Expected<std::unique_ptr<Input>> make_replay_input(const std::string& path);
/// Only in builds with libspnav (MDESC_HAVE_SPACENAV).
diag::Expected<std::unique_ptr<Input>> make_spacenav_input(const SpacenavOptions& options);
/// Only in builds with ROS (MDESC_HAVE_ROS).
diag::Expected<std::unique_ptr<Input>> make_ros_input(const RosInputOptions& options);
diag::Expected<std::unique_ptr<Arm>> make_ros_arm(const RosArmOptions& options);

}  // namespace mdesc::live::detail
