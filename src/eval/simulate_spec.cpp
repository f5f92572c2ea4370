#include "mdesc/eval/simulate_spec.hpp"

#include <fmt/format.h>

#include <filesystem>

#include "mdesc/ground/grounder.hpp"
#include "mdesc/trace/writer.hpp"

namespace mdesc::eval {

diag::Status add_actions(SimulationSpec& spec, const ground::Task& task,
                         const std::vector<std::string>& actions,
                         const std::vector<std::string>& styles) {
  for (std::size_t k = 0; k < actions.size(); ++k) {
    auto parsed = ground::parse_action(task, actions[k]);
    if (!parsed)
      return diag::failure(diag::DiagId::BadOptionValue,
                           fmt::format("--action '{}': {}", actions[k], parsed.error().message));
    SimulatedAction a{std::move(*parsed), ApproachStyle::kAuto};
    if (k < styles.size()) a.style = parse_approach_style(styles[k]).value_or(ApproachStyle::kAuto);
    spec.actions.push_back(std::move(a));
  }
  return {};
}

std::string header_world_name(const std::string& world_path, const std::string& trace_path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path world = fs::absolute(world_path, ec);
  fs::path name = world_path;
  if (!trace_path.empty() && trace_path != "-" && !ec) {
    const fs::path dir = fs::absolute(fs::path(trace_path), ec).parent_path();
    if (!ec) name = world.lexically_relative(dir);
  }
  return name.generic_string();
}

std::string trace_text(const Simulation& sim) {
  std::string text = trace::format_header(sim.header) + "\n";
  for (const auto& r : sim.records) text += trace::format_record(r) + "\n";
  return text;
}

}  // namespace mdesc::eval
