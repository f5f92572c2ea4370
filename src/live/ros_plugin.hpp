#pragma once
// Private to the live module: the ROS plugin's interface. roscpp and rosbag_storage (with
// log4cxx, boost and ICU behind them) cost every process milliseconds at start-up, so they are
// not linked into mdesc: ros_bridge.cpp and bag_bridge.cpp are built into libmdesc_ros.so, which
// load_ros_plugin() opens with dlopen the first time a ROS option is used. C++17 (the plugin
// includes this header too) and no ROS types.

#include <memory>
#include <string>

#include "bag_bridge.hpp"
#include "ros_bridge.hpp"

namespace mdesc::live::detail {

/// Bumped whenever RosPluginApi or a bridge interface changes: a plugin of another version is
/// refused instead of called through a mismatched table.
inline constexpr int kRosPluginAbiVersion = 1;

/// The plugin's factories. Plugin and program are built by the same compiler from the same
/// tree, so the std types cross the boundary as they are.
struct RosPluginApi {
  int abi_version;
  /// The process's node (started once a master answers within `timeout` s); null and `error`.
  std::shared_ptr<ros_bridge::Node> (*acquire_node)(double timeout, std::string& error);
  std::unique_ptr<ros_bridge::KinovaLink> (*make_kinova_link)(
      std::shared_ptr<ros_bridge::Node> node, const std::string& robot);
  std::unique_ptr<ros_bridge::TwistListener> (*make_twist_listener)(
      std::shared_ptr<ros_bridge::Node> node, const std::string& topic);
  /// Creates (truncates) `path` as an uncompressed bag; null and `error` on failure. Null in a
  /// plugin built without rosbag_storage.
  std::unique_ptr<bag_bridge::BagWriter> (*open_bag)(const std::string& path,
                                                     const bag_bridge::Topics& topics,
                                                     std::string& error);
};

/// The plugin's side, defined in ros_bridge.cpp and bag_bridge.cpp: the factories that
/// ros_plugin_entry.cpp puts in the table.
namespace ros_bridge {
std::shared_ptr<Node> acquire_node(double timeout, std::string& error);
std::unique_ptr<KinovaLink> make_kinova_link(std::shared_ptr<Node> node, const std::string& robot);
std::unique_ptr<TwistListener> make_twist_listener(std::shared_ptr<Node> node,
                                                   const std::string& topic);
}  // namespace ros_bridge
namespace bag_bridge {
std::unique_ptr<BagWriter> open_bag(const std::string& path, const Topics& topics,
                                    std::string& error);
}  // namespace bag_bridge

/// The plugin's one exported symbol.
inline constexpr const char* kRosPluginEntryPoint = "mdesc_ros_plugin_api";
extern "C" const RosPluginApi* mdesc_ros_plugin_api();
using RosPluginEntryPoint = const RosPluginApi* (*)();

/// The plugin, loaded once per process (thread-safe; never unloaded: roscpp keeps threads and
/// static state). Searched at $MDESC_ROS_PLUGIN alone when that is set, otherwise at
/// <directory of the executable>/../lib/mdesc/libmdesc_ros.so, then in the install's libdir.
/// Null when it cannot be loaded, `error` naming every path tried and why each failed.
const RosPluginApi* load_ros_plugin(std::string& error);

}  // namespace mdesc::live::detail
