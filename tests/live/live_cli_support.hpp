#pragma once
// Helpers of the tests that run the real `mdesc live` (live_cli_test.cpp, bag_test.cpp): the
// kitchen example, the binary as a child process, short replay traces, NDJSON files.

#include <nlohmann/json.hpp>

#include "live_test_support.hpp"
#include "process.hpp"

namespace mdesc::live::testing {

inline const std::string kDomain = std::string(MDESC_SOURCE_DIR) + "/domains/kitchen.pddl";
inline const std::string kWorld =
    std::string(MDESC_SOURCE_DIR) + "/examples/kitchen/kitchen.world.json";
inline const std::string kTrace =
    std::string(MDESC_SOURCE_DIR) + "/examples/kitchen/pick-sponge.trace.ndjson";
inline constexpr const char* kPick = "pick sponge1 table1 jaco";

/// `mdesc ARGS...` with stdout to dir/out and stderr to dir/err; `env` adds to the environment.
inline Child spawn_mdesc(const TempDir& dir, const std::vector<std::string>& args,
                         int stdin_fd = -1, std::vector<std::string> env = {}) {
  std::vector<std::string> argv{"/bin/sh", "-c", "exec \"$0\" \"$@\" 2>\"$MDESC_TEST_ERR\"",
                                MDESC_BINARY};
  argv.insert(argv.end(), args.begin(), args.end());
  env.insert(env.end(),
             {"MDESC_TEST_ERR=" + (dir.path / "err").string(), "NO_COLOR=1", "TERM=dumb"});
  return Child::spawn(argv, env, MDESC_SOURCE_DIR, dir.path / "out", stdin_fd);
}

/// The exit code, or -1 when it did not exit normally within `timeout`.
inline int exit_code(Child& c, std::chrono::milliseconds timeout) {
  const auto st = c.reap(timeout);
  if (!st || !WIFEXITED(*st)) return -1;
  return WEXITSTATUS(*st);
}

/// `samples` samples of kTrace from sample `first` on, re-timed to start at t = 0, then a grasp
/// at the last sample's time. Sample 250 on, the operator moves every cycle: with fewer moving
/// samples one late cycle on a loaded machine could leave the replay without motion.
inline std::filesystem::path short_trace(const TempDir& dir, std::size_t samples,
                                         std::size_t first = 250) {
  const auto lines = read_lines(kTrace);
  const auto path = dir.path / "short.trace.ndjson";
  std::ofstream out(path);
  out << lines.at(0) << '\n';  // the header
  for (std::size_t i = 0; i < samples && first + 1 + i < lines.size(); ++i) {
    nlohmann::json j = nlohmann::json::parse(lines[first + 1 + i]);
    j["t"] = static_cast<double>(i) * 0.01;
    out << j.dump() << '\n';
  }
  const double t_end = static_cast<double>(samples - 1) * 0.01;
  out << "{\"t\": " << t_end << ", \"event\": \"grasp\"}\n";
  return path;
}

inline std::vector<nlohmann::json> json_lines(const std::filesystem::path& p) {
  std::vector<nlohmann::json> out;
  for (const auto& l : read_lines(p)) out.push_back(nlohmann::json::parse(l, nullptr, false));
  return out;
}

}  // namespace mdesc::live::testing
