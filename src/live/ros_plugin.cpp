// Finds and opens the ROS plugin (ros_plugin.hpp) the first time a ROS option needs it.
#include "ros_plugin.hpp"

#include <dlfcn.h>
#include <fmt/format.h>

#include <cstdlib>
#include <filesystem>
#include <string_view>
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

diag::Expected<const RosPluginApi*> load() {
  std::string tried;
  // Adds a path that did not load, and the reason, to the list of those tried.
  const auto note = [&tried](std::string_view path, std::string_view reason) {
    tried += fmt::format("{}{} ({})", tried.empty() ? "" : "; ", path, reason);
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
      return api;
    }
    dlclose(handle);
  }
  return diag::failure(
      diag::DiagId::DeviceUnavailable,
      fmt::format("cannot load the ROS plugin {} (set MDESC_ROS_PLUGIN to its path); tried {}",
                  kPluginFile, tried));
}

}  // namespace

const diag::Expected<const RosPluginApi*>& load_ros_plugin() {
  static const auto plugin = load();  // once per process; thread-safe initialisation
  return plugin;
}

}  // namespace mdesc::live::detail
