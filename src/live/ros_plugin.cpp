// Finds and opens the ROS plugin (ros_plugin.hpp) the first time a ROS option needs it.
#include "ros_plugin.hpp"

#include <dlfcn.h>
#include <fmt/format.h>

#include <cstdlib>
#include <filesystem>
#include <system_error>
#include <vector>

namespace mdesc::live::detail {
namespace {

constexpr const char* kPluginFile = "libmdesc_ros.so";

/// Where the plugin may be, in order (ros_plugin.hpp). The build tree keeps the installed
/// layout, so build/bin/mdesc finds build/lib/mdesc/ the way bin/mdesc finds lib/mdesc/.
std::vector<std::string> plugin_candidates() {
  if (const char* env = std::getenv("MDESC_ROS_PLUGIN"); env && *env) return {env};
  std::vector<std::string> paths;
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec)
    paths.push_back((exe.parent_path() / ".." / "lib" / "mdesc" / kPluginFile).lexically_normal());
  const std::string installed = std::string(MDESC_PLUGIN_INSTALL_DIR) + "/" + kPluginFile;
  if (paths.empty() || paths.front() != installed) paths.push_back(installed);
  return paths;
}

struct LoadedPlugin {
  const RosPluginApi* api = nullptr;
  std::string error;
};

LoadedPlugin load() {
  LoadedPlugin r;
  std::string tried;
  const auto note = [&tried](const std::string& path, const std::string& why) {
    tried += fmt::format("{}{} ({})", tried.empty() ? "" : "; ", path, why);
  };
  for (const std::string& path : plugin_candidates()) {
    // RTLD_LOCAL: the ROS libraries' symbols stay out of the program's namespace. The handle is
    // never closed (roscpp keeps threads and static state for the life of the process).
    void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
      // dlerror() names the file itself, "PATH: why".
      const char* reason = dlerror();  // the first call clears it
      std::string why = reason ? reason : "cannot be opened";
      if (why.starts_with(path + ": ")) why.erase(0, path.size() + 2);
      note(path, why);
      continue;
    }
    auto entry = reinterpret_cast<RosPluginEntryPoint>(dlsym(handle, kRosPluginEntryPoint));
    const RosPluginApi* api = entry ? entry() : nullptr;
    if (!api) {
      note(path, fmt::format("no {}()", kRosPluginEntryPoint));
    } else if (api->abi_version != kRosPluginAbiVersion) {
      note(path, fmt::format("plugin ABI version {}, this mdesc needs {}", api->abi_version,
                             kRosPluginAbiVersion));
    } else {
      r.api = api;
      return r;
    }
    dlclose(handle);
  }
  r.error =
      fmt::format("cannot load the ROS plugin {} (set MDESC_ROS_PLUGIN to its path); tried {}",
                  kPluginFile, tried);
  return r;
}

}  // namespace

const RosPluginApi* load_ros_plugin(std::string& error) {
  static const LoadedPlugin plugin = load();  // once per process; thread-safe initialisation
  if (!plugin.api) error = plugin.error;
  return plugin.api;
}

}  // namespace mdesc::live::detail
