// The ROS plugin's entry point (C++17, in libmdesc_ros.so): the table of its factories.
#include "ros_plugin.hpp"

namespace mdesc::live::detail {
namespace {

constexpr RosPluginApi kApi{
    kRosPluginAbiVersion,          &ros_bridge::acquire_node,
    &ros_bridge::make_kinova_link, &ros_bridge::make_twist_listener,
#ifdef MDESC_HAVE_ROSBAG
    &bag_bridge::open_bag,
#else
    nullptr,
#endif
};

}  // namespace
}  // namespace mdesc::live::detail

extern "C" __attribute__((visibility("default"))) const mdesc::live::detail::RosPluginApi*
mdesc_ros_plugin_api() {
  return &mdesc::live::detail::kApi;
}
