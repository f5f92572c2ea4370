#include "session.hpp"

#include <fmt/format.h>

#include <cmath>
#include <map>

#include "mdesc/diag/render.hpp"
#include "mdesc/sema/check.hpp"
#include "mdesc/syntax/parser.hpp"

namespace mdesc::cli {

std::unique_ptr<Session> load_session(const SessionPaths& paths, Io& io, ColorMode color,
                                      bool show_warnings) {
  auto s = std::make_unique<Session>();
  diag::DiagnosticEngine diags;
  diag::TextOptions text;
  text.color = use_color(color, io.err_is_tty, io);
  auto fail = [&]() -> std::unique_ptr<Session> {
    io.err << diag::render_text(s->sm, diags.diagnostics(), text);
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
  if (show_warnings) io.err << diag::render_text(s->sm, diags.diagnostics(), text);
  s->model = recognize::MotionModel::build(*s->parsed.domain, *s->task);
  return s;
}

void add_recognizer_options(CLI::App* sub, RecognizerCli& r, bool allow_all) {
  std::vector<std::string> names{"bayes", "argmax", "maxent"};
  if (allow_all) names.push_back("all");
  sub->add_option("--recognizer", r.recognizer,
                  allow_all ? "Recognizer: bayes, argmax, maxent or all (side by side)"
                            : "Recognizer: bayes (default), argmax (the paper) or maxent")
      ->check(CLI::IsMember(names))
      ->default_str("bayes");
  const CLI::Validator positive = finite_positive();
  const CLI::Validator nonneg = finite_nonnegative();
  sub->add_option("--beta", r.params.beta, "bayes/argmax: evidence weight per unit cost")
      ->check(nonneg)->default_val(r.params.beta)->group("Recognizer parameters");
  sub->add_option("--tau", r.params.tau, "bayes: belief decay time constant (s)")
      ->check(positive)->default_val(r.params.tau)->group("Recognizer parameters");
  sub->add_option("--maxent-beta", r.params.maxent_beta, "maxent: rationality per metre of detour (1/m)")
      ->check(nonneg)->default_val(r.params.maxent_beta)->group("Recognizer parameters");
  sub->add_option("--maxent-tau", r.params.maxent_tau, "maxent: decay time constant (s), 0 = none")
      ->check(nonneg)->default_val(r.params.maxent_tau)->group("Recognizer parameters");
  sub->add_option("--threshold", r.params.threshold,
                  "Probability an action needs to be the intention (else 'uncertain')")
      ->check(finite_range(0.0, 1.0))->default_val(r.params.threshold)->group("Recognizer parameters");
  sub->add_option("--lambda", r.params.lambda, "Weight of the proximity term lambda*d/(d+d0)")
      ->check(nonneg)->default_val(r.params.lambda)->group("Recognizer parameters");
  sub->add_option("--d0", r.params.d0, "Distance scale of the proximity term (m)")
      ->check(positive)->default_val(r.params.d0)->group("Recognizer parameters");
  sub->add_option("--eps-v", r.thresholds.eps_v, "Linear idle threshold (m/s)")
      ->check(nonneg)->default_val(r.thresholds.eps_v)->group("Recognizer parameters");
  sub->add_option("--eps-w", r.thresholds.eps_w, "Angular idle threshold (rad/s)")
      ->check(nonneg)->default_val(r.thresholds.eps_w)->group("Recognizer parameters");
  sub->add_option("--eps-d", r.thresholds.eps_d, "'Already there' distance of direction-of (m)")
      ->check(nonneg)->default_val(r.thresholds.eps_d)->group("Recognizer parameters");
  sub->add_option("--max-gap", r.max_gap, "A pause longer than this (s) restarts the belief")
      ->check(positive)->default_val(r.max_gap)->group("Recognizer parameters");
}

recognize::EngineOptions engine_options(const RecognizerCli& r, recognize::RecognizerKind kind) {
  recognize::EngineOptions o;
  o.recognizer = kind;
  o.params = r.params;
  o.thresholds = r.thresholds;
  o.max_gap = r.max_gap;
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
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) out += fmt::format("\\u{:04x}", c);
        else out += c;
    }
  }
  return out + "\"";
}

}  // namespace mdesc::cli
