#include "ground.hpp"

#include <fmt/format.h>

#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <ostream>

#include "mdesc/diag/render.hpp"
#include "mdesc/diag/suggest.hpp"
#include "mdesc/ground/grounder.hpp"
#include "mdesc/ground/limits.hpp"
#include "mdesc/ground/task.hpp"
#include "mdesc/recognize/engine.hpp"
#include "mdesc/recognize/load.hpp"
#include "mdesc/world/world.hpp"
#include "output_file.hpp"
#include "safe_text.hpp"
#include "session.hpp"

namespace mdesc::cli {
namespace {

/// RFC 4180 quoting where a field needs it.
std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

nlohmann::json action_json(const ground::Task& task, ground::ActionRef a) {
  nlohmann::json args = nlohmann::json::array();
  for (auto o : a.args) args.push_back(task.object_names[o]);
  return {{"action", task.schemas[a.schema].name}, {"arguments", std::move(args)}};
}

void print_actions(const ground::Task& task, const ground::GroundActionList& list,
                   const GroundOptions& o, bool color, std::ostream& out) {
  const char* mode = o.reachable ? "reachable" : "applicable";
  switch (o.format) {
    case GroundFormat::kText:
      if (o.count) {
        out << list.size() << '\n';
        return;
      }
      for (auto a : list) {
        if (!color) {
          out << ground::spell(task, a) << '\n';
          continue;
        }
        // Written unfiltered for the bold name: the names themselves are escaped here.
        out << "(\033[1m" << escape_unsafe(task.schemas[a.schema].name) << "\033[0m";
        for (auto obj : a.args) out << ' ' << escape_unsafe(task.object_names[obj]);
        out << ")\n";
      }
      return;
    case GroundFormat::kJson: {
      nlohmann::json doc = {{"mode", mode}, {"count", list.size()}};
      if (!o.count) {
        nlohmann::json actions = nlohmann::json::array();
        for (auto a : list) actions.push_back(action_json(task, a));
        doc["actions"] = std::move(actions);
      }
      out << doc.dump(2) << '\n';
      return;
    }
    case GroundFormat::kNdjson:
      if (o.count) {
        out << nlohmann::json{{"mode", mode}, {"count", list.size()}}.dump() << '\n';
        return;
      }
      for (auto a : list) out << action_json(task, a).dump() << '\n';
      return;
    case GroundFormat::kCsv:
      if (o.count) {
        out << "count\n" << list.size() << '\n';
        return;
      }
      out << "action,arguments\n";
      for (auto a : list) {
        std::string args;
        for (auto obj : a.args) args += (args.empty() ? "" : " ") + task.object_names[obj];
        out << csv_field(task.schemas[a.schema].name) << ',' << csv_field(args) << '\n';
      }
      return;
  }
}

}  // namespace

void setup_ground(CLI::App& app, RunState& state) {
  auto opts = std::make_shared<GroundOptions>();
  auto* sub = app.add_subcommand(
      "ground", "List the grounded actions applicable in a world (or ever reachable)");
  sub->add_option("DOMAIN", opts->domain, "PDDL domain file")->required()->type_name("PDDL");
  sub->add_option("WORLD", opts->world, "World: a *.world.json file or a PDDL problem")
      ->required()
      ->type_name("JSON|PDDL");
  add_geometry_option(sub, opts->geometry);
  sub->add_flag("--reachable", opts->reachable,
                "List the actions that can ever become applicable (relaxed reachability, the "
                "set Fast Downward's translator instantiates) instead of those applicable now");
  sub->add_option("--schema", opts->action,
                  "Only grounded actions of this action schema (an action's name)")
      ->type_name("NAME");
  sub->add_flag("--count", opts->count, "Print only the number of grounded actions");
  sub->add_option("--max-actions", opts->max_actions,
                  "Stop with an error when one action schema needs more than this many grounded "
                  "actions or evaluation steps")
      ->check(count_check())
      ->check(CLI::Range(std::uint64_t{1}, std::numeric_limits<std::uint64_t>::max()))
      ->default_val(opts->max_actions);
  add_choice<GroundFormat>(sub, "--format", opts->format,
                           {{"text", GroundFormat::kText},
                            {"json", GroundFormat::kJson},
                            {"ndjson", GroundFormat::kNdjson},
                            {"csv", GroundFormat::kCsv}},
                           "Output format: text, json, ndjson or csv");
  add_color_option(sub, opts->color);
  sub->footer(
      "Example:\n"
      "  mdesc ground domains/kitchen.pddl examples/kitchen/kitchen.world.json\n"
      "  (pick bottle1 table1 jaco)\n"
      "  (pick cup1 table1 jaco)\n"
      "  (pick sponge1 table1 jaco)\n"
      "  mdesc ground --reachable --count domains/kitchen.pddl \\\n"
      "      examples/kitchen/kitchen.problem.pddl --geometry "
      "examples/kitchen/kitchen.geometry.json\n"
      "  8\n"
      "\n"
      "Exit status: 0 success, 2 usage or input error (unreadable file, parse error, invalid\n"
      "world, numeric fluents or durative actions, which grounding cannot evaluate).");
  add_output_option(sub, opts->output, "the grounded actions");
  sub->final_callback([opts, &state] {
    state.exit_code =
        run_with_output(opts->output, state.io, [&](Io& io) { return run_ground(*opts, io); });
  });
}

int run_ground(const GroundOptions& o, Io& io) {
  diag::DiagnosticEngine diags;
  recognize::LoadOptions options;
  options.domain_warnings = false;  // lint's business, not grounding's
  options.build_model = !o.reachable;
  const recognize::LoadResult loaded =
      recognize::load_task({o.domain, o.world, o.geometry, {}, {}}, diags, options);
  diag::TextOptions text;
  text.color = use_color(o.color, io.err_is_tty, io);
  auto render = [&](const std::vector<diag::Diagnostic>& list) {
    io.err_raw(text.color) << diag::render_text(loaded.task->sm, list, text);
  };
  if (report_unreadable_domain(loaded, o.domain, io)) return kExitInput;
  switch (loaded.stage) {
    case recognize::LoadStage::kLoaded:
      break;
    case recognize::LoadStage::kDomainInvalid: {  // its errors only
      std::vector<diag::Diagnostic> errors;
      for (const auto& d : diags.diagnostics())
        if (d.severity == diag::Severity::kError) errors.push_back(d);
      render(errors);
      return kExitInput;
    }
    default:
      render(diags.diagnostics());
      return kExitInput;
  }
  render(diags.diagnostics());  // warnings
  const ground::Task* task = &*loaded.task->task;

  std::optional<ground::SchemaId> only;
  if (!o.action.empty()) {
    only = task->find_schema(o.action);
    if (!only) {
      std::vector<std::string> names;
      for (const auto& s : task->schemas) names.push_back(s.name);
      const auto near = diag::closest_match(o.action, names);
      io.err << fmt::format("mdesc: error: the domain has no action '{}'{}\n", o.action,
                            near ? fmt::format("; did you mean '{}'?", *near) : std::string());
      return kExitInput;
    }
  }
  ground::set_max_work(o.max_actions);
  ground::GroundActionList list;
  try {
    if (o.reachable) {
      // The relaxed set ignores the `reachable` gates of :motion: objects move (a trace's
      // objects lines), so an action out of reach now may come within reach later.
      list = ground::Grounder(*task).reachable();
    } else {
      // Applicable now means what the recognizer chooses among: an action whose :motion has a
      // `reachable` gate that is closed in this world is excluded, as score, explain and eval
      // exclude it. The engine decides, so that ground cannot disagree with them.
      const recognize::Engine engine(*task, *loaded.task->model, recognize::EngineOptions{});
      list = engine.feasible();
    }
  } catch (const ground::GroundingLimitExceeded& e) {
    io.err << "mdesc: error: " << e.what() << '\n';
    return kExitInput;
  }
  if (only) {
    ground::GroundActionList filtered;
    for (auto a : list)
      if (a.schema == *only) filtered.push(a.schema, a.args);
    list = std::move(filtered);
  }
  const bool color = use_color(o.color, io.out_is_tty, io);
  print_actions(*task, list, o, color, io.out_raw(color));
  return kExitOk;
}

}  // namespace mdesc::cli
