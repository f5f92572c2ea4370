// `mdesc ground DOMAIN WORLD`: the grounded actions applicable in the world's state, or with
// --reachable those that can ever become applicable (relaxed reachability). The printers are
// ground/print.hpp.

#include <limits>

#include "commands.hpp"
#include "mdesc/ground/grounder.hpp"
#include "mdesc/ground/limits.hpp"
#include "mdesc/ground/print.hpp"
#include "mdesc/recognize/engine.hpp"
#include "mdesc/recognize/load.hpp"
#include "safe_text.hpp"
#include "session.hpp"
#include "subcommand.hpp"

namespace mdesc::cli {
namespace {

using ground::PrintFormat;

struct GroundOptions {
  SessionPaths paths;
  std::string action;  ///< --schema: only this action schema
  /// Work allowed per action schema (ground::Task::max_work): grounded actions, bindings tried
  /// and quantifier steps. Past it grounding stops with exit 2 instead of exhausting memory.
  std::uint64_t max_actions = 10'000'000;
  ground::PrintOptions shown;  ///< --format, --count, --reachable
  ColorMode color = ColorMode::kAuto;
  std::string output;  ///< -o: the result to this file instead of standard output
};

/// Loads the task as grounding needs it and prints the diagnostics; null after an error.
std::unique_ptr<recognize::LoadedTask> load_for_grounding(const GroundOptions& o, Io& io) {
  recognize::LoadOptions options;
  options.domain_warnings = false;  // lint's business, not grounding's
  options.build_model = !o.shown.reachable;
  recognize::LoadReportOptions report;
  report.color = use_color(o.color, io.err_is_tty, io);
  report.warnings = true;        // the world's, say
  report.point_at_lint = false;  // a domain with errors: its errors only
  return print_load(recognize::load_reported(
                        {o.paths.domain, o.paths.world, o.paths.geometry, {}, {}}, options, report),
                    io, report.color);
}

int run_ground(const GroundOptions& o, Io& io) {
  const auto loaded = load_for_grounding(o, io);
  if (!loaded) return kExitInput;
  const ground::Task& task = *loaded->task;
  ground::set_max_work(o.max_actions);
  const auto* model = loaded->model ? &*loaded->model : nullptr;
  const auto list = recognize::grounded_actions(task, model, o.shown.reachable, o.action);
  if (!list) return input_error(io, list.error());
  ground::PrintOptions shown = o.shown;
  const bool color = use_color(o.color, io.out_is_tty, io);
  // Written unfiltered for the bold names: the names themselves are escaped.
  if (color) shown.bold_escaping = [](std::string_view s) { return escape_unsafe(s); };
  ground::print_actions(task, *list, shown, io.out_raw(color));
  return kExitOk;
}

}  // namespace

void setup_ground(CLI::App& app, RunState& state) {
  auto [opts, sub] = add_subcommand<GroundOptions>(app, "ground");
  sub->add_option("DOMAIN", opts->paths.domain, "PDDL domain file")->required()->type_name("PDDL");
  sub->add_option("WORLD", opts->paths.world, "World: a *.world.json file or a PDDL problem")
      ->required()
      ->type_name("JSON|PDDL");
  add_geometry_option(sub, opts->paths.geometry);
  sub->add_flag("--reachable", opts->shown.reachable,
                "List the actions that can ever become applicable (relaxed reachability, the "
                "set Fast Downward's translator instantiates) instead of those applicable now");
  sub->add_option("--schema", opts->action,
                  "Only grounded actions of this action schema (an action's name)")
      ->type_name("NAME");
  sub->add_flag("--count", opts->shown.count, "Print only the number of grounded actions");
  sub->add_option("--max-actions", opts->max_actions,
                  "Stop with an error when one action schema needs more than this many grounded "
                  "actions or evaluation steps")
      ->check(count_check())
      ->check(CLI::Range(std::uint64_t{1}, std::numeric_limits<std::uint64_t>::max()))
      ->default_val(opts->max_actions);
  add_choice<PrintFormat>(sub, "--format", opts->shown.format,
                          {{"text", PrintFormat::kText},
                           {"json", PrintFormat::kJson},
                           {"ndjson", PrintFormat::kNdjson},
                           {"csv", PrintFormat::kCsv}},
                          "Output format: text, json, ndjson or csv");
  add_color_option(sub, opts->color);
  finish_subcommand(sub, state, opts->output, "the grounded actions",
                    [opts](Io& io) { return run_ground(*opts, io); });
}

}  // namespace mdesc::cli
