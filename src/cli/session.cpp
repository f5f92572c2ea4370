#include "session.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>

#include "mdesc/diag/render.hpp"
#include "mdesc/sema/check.hpp"
#include "mdesc/syntax/parser.hpp"
#include "mdesc/trace/reader.hpp"

namespace mdesc::cli {

std::unique_ptr<Session> load_session(const SessionPaths& paths, Io& io, ColorMode color,
                                      bool show_warnings) {
  auto s = std::make_unique<Session>();
  diag::DiagnosticEngine diags;
  diag::TextOptions text;
  text.color = use_color(color, io.err_is_tty, io);
  auto fail = [&]() -> std::unique_ptr<Session> {
    io.err_raw(text.color) << diag::render_text(s->sm, diags.diagnostics(), text);
    return nullptr;
  };
  const source::ReadResult r = s->sm.read_file(paths.domain);
  if (!r.ok()) {
    io.err << fmt::format("mdesc: error: cannot read '{}': {}\n", paths.domain, r.message);
    return nullptr;
  }
  s->parsed = syntax::parse_file(s->sm, r.file, diags);
  if (diags.has_errors()) return fail();
  if (!s->parsed.domain) {
    io.err << fmt::format("mdesc: error: '{}' is not a PDDL domain (define (domain ...))\n",
                          paths.domain);
    return nullptr;
  }
  sema::CheckOptions check;
  check.hygiene = show_warnings;
  sema::check_domain(s->sm, *s->parsed.domain, diags, check);
  if (diags.has_errors()) {
    io.err << fmt::format("mdesc: error: '{}' has errors; 'mdesc lint {}' lists them\n",
                          paths.domain, paths.domain);
    return fail();
  }
  world::LoadedWorld loaded = world::load_world(s->sm, paths.world, paths.geometry, diags);
  s->symbols = std::make_unique<world::DomainSymbols>(*s->parsed.domain);
  if (loaded.world && !diags.has_errors() && !world::has_errors(loaded.issues))
    world::validate_world(*s->symbols, *loaded.world, loaded.issues);
  world::report_issues(s->sm, loaded.issues, diags);
  if (!loaded.world || diags.has_errors()) return fail();
  s->world = std::move(loaded.world);
  s->task = ground::compile_task(*s->symbols, *s->world, diags);
  if (!s->task) return fail();
  if (show_warnings) io.err_raw(text.color) << diag::render_text(s->sm, diags.diagnostics(), text);
  s->model = recognize::MotionModel::build(*s->parsed.domain, *s->task);
  return s;
}

void world_may_be_a_trace(SessionPaths& paths, std::vector<std::string>& traces) {
  auto ends_with = [](const std::string& s, std::string_view suffix) {
    return s.size() >= suffix.size() &&
           s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
  };
  const std::string& w = paths.world;
  if (w.empty() || !(ends_with(w, ".ndjson") || ends_with(w, ".jsonl") || ends_with(w, ".csv")))
    return;
  traces.insert(traces.begin(), w);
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
  trace::OpenedTrace opened = trace::open_trace(trace, {});
  trace::TraceRecord r;
  if (opened.reader) opened.reader->next(r);
  const auto& header = opened.reader ? opened.reader->header() : std::nullopt;
  if (!header || !header->world || header->world->empty()) {
    io_.err << fmt::format(
        "mdesc: error: {}: the trace names no world (a header line with \"world\"); give WORLD "
        "(a *.world.json or *.pddl file) before the traces\n",
        shown);
    return nullptr;
  }
  const std::filesystem::path w(*header->world);
  const std::filesystem::path resolved =
      w.is_absolute() ? w : std::filesystem::path(trace).parent_path() / w;
  return load(resolved.lexically_normal().string());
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

void add_world_options(CLI::App* sub, SessionPaths& paths, ColorMode& color) {
  sub->add_option("--geometry", paths.geometry,
                  "Geometry JSON (objects[].attributes, manipulator, reachability) for a PDDL "
                  "problem world");
  const std::map<std::string, ColorMode> colors{
      {"auto", ColorMode::kAuto}, {"always", ColorMode::kAlways}, {"never", ColorMode::kNever}};
  sub->add_option("--color", color, "Colour: auto, always or never")
      ->transform(CLI::CheckedTransformer(colors, CLI::ignore_case))
      ->default_str("auto");
}

std::string json_number(double v) {
  if (!std::isfinite(v)) return "null";
  return fmt::format("{}", v);
}

std::string json_value(double v) {
  if (!std::isfinite(v)) return "null";
  if (v == 0) return "0";  // no "-0"
  return fmt::format("{:.6g}", v);
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string json_string(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\t':
        out += "\\t";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20)
          out += fmt::format("\\u{:04x}", c);
        else
          out += c;
    }
  }
  return out + "\"";
}

}  // namespace mdesc::cli
