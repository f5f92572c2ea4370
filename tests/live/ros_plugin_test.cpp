// The ROS side as a plugin (src/live/ros_plugin.hpp): the mdesc binary links no ROS library
// (they cost every process milliseconds at start-up), and a plugin that cannot be loaded makes
// each ROS option an input error naming the paths tried. That the plugin works when found is
// what ros_test.cpp and bag_test.cpp exercise: they run through it.
#include <gtest/gtest.h>

#include "live_cli_support.hpp"
#include "mdesc/live/bag.hpp"
#include "mdesc/live/input.hpp"

namespace mdesc::live {
namespace {

using namespace std::chrono_literals;
using testing::Child;
using testing::exit_code;
using testing::kDomain;
using testing::kTrace;
using testing::kWorld;
using testing::spawn_mdesc;
using testing::TempDir;

TEST(LiveRosPlugin, TheMdescBinaryLinksNoRosLibrary) {
  TempDir dir;
  // ldd lists the whole closure of shared libraries the loader maps at start-up.
  Child ldd = Child::spawn({"/usr/bin/ldd", MDESC_BINARY}, {}, MDESC_SOURCE_DIR, dir.path / "out");
  ASSERT_EQ(exit_code(ldd, 20s), 0);
  const std::string libraries = testing::slurp(dir.path / "out");
  ASSERT_NE(libraries.find("libc.so"), std::string::npos) << libraries;
  for (const char* ros :
       {"libros", "librosbag", "liblog4cxx", "libboost", "libicu", "libconsole_bridge"}) {
    EXPECT_EQ(libraries.find(ros), std::string::npos) << ros << " in\n" << libraries;
  }
}

/// `mdesc live` with one ROS option and MDESC_ROS_PLUGIN set to `plugin`: its stderr.
std::string run_with_plugin(const TempDir& dir, const std::string& plugin,
                            std::vector<std::string> ros_option) {
  std::vector<std::string> args{"live", kDomain, kWorld};
  if (ros_option.front() != "--input") args.insert(args.end(), {"--input", "replay:" + kTrace});
  args.insert(args.end(), ros_option.begin(), ros_option.end());
  Child live = spawn_mdesc(dir, args, -1, {"MDESC_ROS_PLUGIN=" + plugin});
  EXPECT_EQ(exit_code(live, 20s), 2) << "mdesc live " << ros_option.front();
  EXPECT_EQ(testing::slurp(dir.path / "out"), "") << "nothing ran";
  return testing::slurp(dir.path / "err");
}

TEST(LiveRosPlugin, AMissingPluginMakesEveryRosOptionAnInputErrorNamingThePath) {
  TempDir dir;
  const std::string missing = "/nonexistent/libmdesc_ros.so";
  const std::vector<std::vector<std::string>> options{
      {"--arm", "ros"}, {"--input", "ros"}, {"--record-bag", (dir.path / "run.bag").string()}};
  for (const auto& option : options) {
    const std::string err = run_with_plugin(dir, missing, option);
    // A device the live mode needs does not answer, whether the plugin is missing or the
    // build has no ROS.
    EXPECT_NE(err.find("[MD0903]"), std::string::npos) << err;
    if (option.front() == "--record-bag" ? built_with_rosbag() : built_with_ros()) {
      EXPECT_NE(err.find("cannot load the ROS plugin libmdesc_ros.so"), std::string::npos) << err;
      // The path tried, with dlerror()'s reason.
      EXPECT_NE(err.find(missing + " ("), std::string::npos) << err;
      EXPECT_NE(err.find("No such file"), std::string::npos) << err;
    } else {
      EXPECT_NE(err.find("built without"), std::string::npos) << err;
    }
  }
  EXPECT_FALSE(std::filesystem::exists(dir.path / "run.bag"));
}

TEST(LiveRosPlugin, ALibraryWithoutTheEntryPointIsRefused) {
  if (!built_with_ros()) GTEST_SKIP() << "built without ROS 1 (libroscpp-dev, python3-gencpp)";
  TempDir dir;
  // A real shared library, but not the plugin.
  const std::string err = run_with_plugin(dir, "libm.so.6", {"--arm", "ros"});
  EXPECT_NE(err.find("libm.so.6 (no mdesc_ros_plugin_api())"), std::string::npos) << err;
}

}  // namespace
}  // namespace mdesc::live
