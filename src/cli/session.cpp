#include "session.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "mdesc/trace/header_world.hpp"
#include "subcommand.hpp"

namespace mdesc::cli {

std::unique_ptr<Session> print_load(recognize::ReportedLoad loaded, Io& io, bool color) {
  io.err << loaded.message;
  io.err_raw(color) << loaded.diagnostics;  // rendered, safe already
  return std::move(loaded.task);
}

std::unique_ptr<Session> load_session(const SessionPaths& paths, Io& io, ColorMode color,
                                      bool show_warnings) {
  recognize::LoadOptions options;
  options.hygiene = show_warnings;
  recognize::LoadReportOptions report;
  report.color = use_color(color, io.err_is_tty, io);
  report.warnings = show_warnings;
  return print_load(recognize::load_reported({paths.domain, paths.world, paths.geometry, {}, {}},
                                             options, report),
                    io, report.color);
}

void world_may_be_a_trace(SessionPaths& paths, std::vector<std::string>& traces) {
  if (!trace::named_like_trace(paths.world)) return;
  traces.insert(traces.begin(), paths.world);
  paths.world.clear();
}

SessionSet session_set(const SessionPaths& paths, Io& io, ColorMode color) {
  recognize::LoadReportOptions report;
  report.color = use_color(color, io.err_is_tty, io);
  return SessionSet({paths.domain, paths.world, paths.geometry, {}, {}}, report);
}

bool trace_jobs(SessionSet& sessions, const std::vector<std::string>& traces,
                std::vector<eval::TraceJob>& jobs, Io& io) {
  for (const auto& t : traces) {
    std::string message, diagnostics;
    const Session* s = sessions.for_trace(t, message, diagnostics);
    io.err << message;
    io.err_raw(sessions.report().color) << diagnostics;  // rendered, safe already
    if (!s) return false;
    jobs.push_back({t, s});
  }
  return true;
}

void add_recognizer_options(CLI::App* sub, RecognizerCli& r, bool allow_all) {
  std::vector<std::string> names;
  for (auto k : recognize::kAllRecognizers) names.emplace_back(recognize::recognizer_name(k));
  if (allow_all) names.push_back("all");
  r.recognizer = std::string(recognize::recognizer_name(recognize::kDefaultRecognizer));
  r.recognizer_option =
      sub->add_option("--recognizer", r.recognizer,
                      allow_all
                          ? "Recognizer: fused (the default), bayes, argmax (the paper), maxent, "
                            "or all (side by side)"
                          : "Recognizer: fused (the default), bayes, argmax (the paper) or maxent")
          ->check(CLI::IsMember(names))
          ->default_str(r.recognizer);
  const CLI::Validator positive = finite_positive();
  const CLI::Validator nonneg = finite_nonnegative();
  for (const recognize::ParamSpec& p : recognize::param_specs()) {
    double& value = p.ref(r.engine);
    CLI::Option* opt = sub->add_option(fmt::format("--{}", p.name), value, std::string(p.help))
                           ->check(p.strictly_positive ? positive
                                   : p.max             ? finite_range(p.min, *p.max)
                                                       : nonneg)
                           ->default_val(value)
                           ->group("Recognizer parameters");
    r.param_options.emplace_back(p.name, opt);
  }
  sub->add_option("--params", r.params_file,
                  "Recognizer and parameters fitted by 'mdesc fit' (PARAMS.json); options given "
                  "here override it")
      ->group("Recognizer parameters");
}

bool resolve_recognizer(RecognizerCli& r, Io& io) {
  if (!r.params_file.empty()) {
    const auto f = recognize::read_params_file(r.params_file);
    if (!f) {
      input_error(io, diag::failure(f.error().id, "--params: " + f.error().message));
      return false;
    }
    std::vector<std::string> keep;  // options given on the command line win over the file
    for (const auto& [name, opt] : r.param_options)
      if (opt && opt->count() > 0) keep.push_back(name);
    recognize::apply_params(*f, r.engine, keep);
    if (!r.recognizer_option || r.recognizer_option->count() == 0)
      r.recognizer = std::string(recognize::recognizer_name(f->recognizer));
  }
  if (auto k = recognize::parse_recognizer(r.recognizer)) r.engine.recognizer = *k;
  return true;
}

void add_task_arguments(CLI::App* sub, SessionPaths& paths, WorldFrom world, bool required) {
  CLI::Option* domain =
      sub->add_option("DOMAIN", paths.domain, "PDDL domain file")->type_name("PDDL");
  CLI::Option* w =
      sub->add_option("WORLD", paths.world,
                      world == WorldFrom::kArgument
                          ? "World: a *.world.json file or a PDDL problem"
                          : "World: a *.world.json file or a PDDL problem (optional "
                            "when every trace's header names one)")
          // With headers naming the world, the second argument is a trace.
          ->type_name(world == WorldFrom::kArgument ? "JSON|PDDL" : "JSON|PDDL|NDJSON|CSV");
  if (required) {
    domain->required();
    w->required();
  }
}

void add_world_options(CLI::App* sub, SessionPaths& paths, ColorMode& color) {
  add_geometry_option(sub, paths.geometry);
  add_color_option(sub, color);
}

}  // namespace mdesc::cli
