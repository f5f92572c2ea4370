#include "session.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "mdesc/diag/render.hpp"
#include "mdesc/trace/header_world.hpp"

namespace mdesc::cli {

bool report_unreadable_domain(const recognize::LoadResult& r, const std::string& domain, Io& io) {
  if (r.stage == recognize::LoadStage::kDomainUnreadable) {
    io.err << fmt::format("mdesc: error: cannot read '{}': {}\n", domain, r.message);
    return true;
  }
  if (r.stage == recognize::LoadStage::kNotADomain) {
    io.err << fmt::format("mdesc: error: '{}' is not a PDDL domain (define (domain ...))\n",
                          domain);
    return true;
  }
  return false;
}

std::unique_ptr<Session> load_session(const SessionPaths& paths, Io& io, ColorMode color,
                                      bool show_warnings) {
  diag::DiagnosticEngine diags;
  recognize::LoadOptions options;
  options.hygiene = show_warnings;
  recognize::LoadResult r =
      recognize::load_task({paths.domain, paths.world, paths.geometry, {}, {}}, diags, options);
  if (report_unreadable_domain(r, paths.domain, io)) return nullptr;
  if (r.stage == recognize::LoadStage::kDomainInvalid)
    io.err << fmt::format("mdesc: error: '{}' has errors; 'mdesc lint {}' lists them\n",
                          paths.domain, paths.domain);
  diag::TextOptions text;
  text.color = use_color(color, io.err_is_tty, io);
  if (!r.ok() || show_warnings)
    io.err_raw(text.color) << diag::render_text(r.task->sm, diags.diagnostics(), text);
  if (!r.ok()) return nullptr;
  return std::move(r.task);
}

void world_may_be_a_trace(SessionPaths& paths, std::vector<std::string>& traces) {
  if (!trace::named_like_trace(paths.world)) return;
  traces.insert(traces.begin(), paths.world);
  paths.world.clear();
}

Session* SessionSet::load(const std::string& world) {
  for (auto& [w, s] : loaded_)
    if (w == world) return s.get();
  if (std::find(failed_.begin(), failed_.end(), world) != failed_.end()) return nullptr;
  SessionPaths p = paths_;
  p.world = world;
  auto s = load_session(p, io_, color_);
  if (!s) {
    failed_.push_back(world);
    return nullptr;
  }
  loaded_.emplace_back(world, std::move(s));
  return loaded_.back().second.get();
}

Session* SessionSet::common() {
  if (paths_.world.empty()) return nullptr;
  return load(paths_.world);
}

Session* SessionSet::for_trace(const std::string& trace) {
  if (!paths_.world.empty()) return load(paths_.world);
  const std::string shown = trace == "-" ? "<stdin>" : trace;
  if (trace == "-") {
    io_.err << "mdesc: error: give WORLD to read a trace from standard input\n";
    return nullptr;
  }
  const std::optional<std::string> world = trace::header_world(trace);
  if (!world) {
    io_.err << fmt::format(
        "mdesc: error: {}: the trace names no world (a header line with \"world\"); give WORLD "
        "(a *.world.json or *.pddl file) before the traces\n",
        shown);
    return nullptr;
  }
  return load(*world);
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
    const recognize::ParamsFile f = recognize::read_params_file(r.params_file);
    if (!f.error.empty()) {
      io.err << fmt::format("mdesc: error: --params: {}\n", f.error);
      return false;
    }
    std::vector<std::string> keep;  // options given on the command line win over the file
    for (const auto& [name, opt] : r.param_options)
      if (opt && opt->count() > 0) keep.push_back(name);
    recognize::apply_params(f, r.engine, keep);
    if (!r.recognizer_option || r.recognizer_option->count() == 0)
      r.recognizer = std::string(recognize::recognizer_name(f.recognizer));
  }
  if (auto k = recognize::parse_recognizer(r.recognizer)) r.engine.recognizer = *k;
  return true;
}

recognize::EngineOptions engine_options(const RecognizerCli& r, recognize::RecognizerKind kind) {
  recognize::EngineOptions o = r.engine;
  o.recognizer = kind;
  return o;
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
