#pragma once
// Private to the live module: the ROS plugin's interface. roscpp and rosbag_storage (with
// log4cxx, boost and ICU behind them) cost every process milliseconds at start-up, so they are
// not linked into mdesc: ros_bridge.cpp and bag_bridge.cpp are built into libmdesc_ros.so, which
// load_ros_plugin() opens with dlopen the first time a ROS option is used. C++17 (the plugin
// includes this header too) and no ROS types.
//
// The plugin is C++17 (see ros_bridge.hpp), and diag's headers are C++20, so its factories
// cannot return diag::Expected: a plugin function that fails throws std::runtime_error (a
// rosbag_storage exception passes through as it is), and the program's side, call_plugin()
// below, turns it into the diag::Expected that every other failure of the live module is.

#include <memory>
#include <string>

#include "bag_bridge.hpp"
#include "ros_bridge.hpp"

namespace mdesc::live::detail {

/// Bumped whenever RosPluginApi or a bridge interface changes: a plugin of another version is
/// refused instead of called through a mismatched table.
inline constexpr int kRosPluginAbiVersion = 2;

/// The plugin's factories. Plugin and program are built by the same compiler from the same
/// tree, so the std types cross the boundary as they are.
struct RosPluginApi {
  int abi_version;
  /// The process's node (started once a master answers within `timeout` s); throws why not.
  std::shared_ptr<ros_bridge::Node> (*acquire_node)(double timeout);
  std::unique_ptr<ros_bridge::KinovaLink> (*make_kinova_link)(
      std::shared_ptr<ros_bridge::Node> node, const std::string& robot);
  std::unique_ptr<ros_bridge::TwistListener> (*make_twist_listener)(
      std::shared_ptr<ros_bridge::Node> node, const std::string& topic);
  /// Creates (truncates) `path` as an uncompressed bag; throws why not. Null in a plugin built
  /// without rosbag_storage.
  std::unique_ptr<bag_bridge::BagWriter> (*open_bag)(const std::string& path,
                                                     const bag_bridge::Topics& topics);
};

/// The plugin's side, defined in ros_bridge.cpp and bag_bridge.cpp: the factories that
/// ros_plugin_entry.cpp puts in the table.
namespace ros_bridge {
std::shared_ptr<Node> acquire_node(double timeout);
std::unique_ptr<KinovaLink> make_kinova_link(std::shared_ptr<Node> node, const std::string& robot);
std::unique_ptr<TwistListener> make_twist_listener(std::shared_ptr<Node> node,
                                                   const std::string& topic);
}  // namespace ros_bridge
namespace bag_bridge {
std::unique_ptr<BagWriter> open_bag(const std::string& path, const Topics& topics);
}  // namespace bag_bridge

/// The plugin's one exported symbol.
inline constexpr const char* kRosPluginEntryPoint = "mdesc_ros_plugin_api";
extern "C" const RosPluginApi* mdesc_ros_plugin_api();
using RosPluginEntryPoint = const RosPluginApi* (*)();

}  // namespace mdesc::live::detail

#if __cplusplus >= 202002L
// The program's side (C++20: not compiled into the plugin).
#include <exception>
#include <type_traits>

#include "mdesc/diag/expected.hpp"

namespace mdesc::live::detail {

/// The plugin, loaded once per process (thread-safe; never unloaded: roscpp keeps threads and
/// static state). Searched at $MDESC_ROS_PLUGIN alone when that is set, otherwise at
/// <directory of the executable>/../lib/mdesc/libmdesc_ros.so, then in the install's libdir.
/// Fails (MD0903) when it cannot be loaded, naming every path tried and why each failed.
const diag::Expected<const RosPluginApi*>& load_ros_plugin();

/// The result of `call()`, a call into the plugin (diag::Status for a void call), or what it
/// threw as a failure of kind `id`.
template <class Call>
auto call_plugin(diag::DiagId id, Call&& call) {
  using R = std::invoke_result_t<Call>;
  using Result = std::conditional_t<std::is_void_v<R>, diag::Status, diag::Expected<R>>;
  try {
    if constexpr (std::is_void_v<R>) {
      call();
      return Result();
    } else {
      return Result(call());
    }
  } catch (const std::exception& e) {
    return Result(diag::failure(id, e.what()));
  }
}

}  // namespace mdesc::live::detail
#endif
