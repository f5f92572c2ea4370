#include "lint.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <memory>
#include <optional>
#include <ostream>
#include <sstream>

#include "commands.hpp"
#include "mdesc/diag/diagnostic.hpp"
#include "mdesc/diag/fixit.hpp"
#include "mdesc/diag/render.hpp"
#include "mdesc/diag/suggest.hpp"
#include "mdesc/ground/applicability.hpp"
#include "mdesc/sema/check.hpp"
#include "mdesc/source/source.hpp"
#include "mdesc/syntax/parser.hpp"
#include "mdesc/trace/diagnose.hpp"
#include "mdesc/trace/reader.hpp"
#include "mdesc/world/world.hpp"
#include "output_file.hpp"

namespace mdesc::cli {
namespace {

namespace fs = std::filesystem;

/// --fix repeats while fixing changes something, so that fix-its held back because they
/// overlapped another get their turn on the fixed text; bounded in case two fixes disagree.
constexpr int kMaxFixPasses = 4;

/// Whether `path` ends with `suffix` (lower case), in any case.
bool has_extension(std::string_view path, std::string_view suffix) {
  if (path.size() < suffix.size()) return false;
  std::string ext(path.substr(path.size() - suffix.size()));
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  return ext == suffix;
}

bool is_world_json(std::string_view path) { return has_extension(path, ".json"); }

/// The plausible median sample period of a trace (s): a teleoperation recording is sampled
/// at 1 kHz to 1 Hz; outside that the times are likely in another unit.
constexpr double kMinPlausiblePeriod = 1e-3;
constexpr double kMaxPlausiblePeriod = 1.0;

/// A trace by its name (.ndjson, .jsonl, .csv) or, for any name, by an NDJSON header line.
bool is_trace(std::string_view path, std::string_view text) {
  for (std::string_view ext : {".ndjson", ".jsonl", ".csv"})
    if (has_extension(path, ext)) return true;
  const std::string_view first = text.substr(0, text.find('\n'));
  return first.find("\"mdesc_trace\"") != std::string_view::npos;
}

/// Checks "objects" entries of a trace against the world's objects and attributes.
trace::AttributeResolver resolver_for_world(const world::World& w) {
  return [&w](std::string_view object, std::string_view attribute,
              descriptor::AttributeKind kind) -> std::optional<std::string> {
    const world::WorldObject* o = w.find_object(object);
    if (!o) return fmt::format("the world has no object \"{}\"", object);
    const world::WorldAttribute* a = o->find_attribute(attribute);
    if (!a) return fmt::format("{} has no attribute \"{}\" in the world", o->name, attribute);
    if (descriptor::kind_of(a->value) != kind)
      return fmt::format("{}.{} is a {} in the world, not a {}", o->name, a->name,
                         descriptor::kind_name(descriptor::kind_of(a->value)),
                         descriptor::kind_name(kind));
    return std::nullopt;
  };
}

/// `lint DOMAIN WORLD TRACE`: every line the trace reader rejects (objects the world lacks
/// among them), hand positions far outside the arm's reach (once, with their count) and an
/// implausible median sample period. `w` is the world given before the trace, if any.
void lint_trace(const source::SourceManager& sm, source::FileId file, std::string_view path,
                const world::World* w, diag::DiagnosticEngine& engine) {
  std::istringstream in{std::string(sm.text(file))};
  trace::TraceReaderOptions options;
  if (w) options.resolve = resolver_for_world(*w);
  const trace::TraceFormat format =
      trace::format_from_extension(path).value_or(trace::format_from_content(sm.text(file)));
  auto reader = trace::make_reader(in, format, std::move(options));
  const world::ReachModel reach = w ? world::reach_model(*w) : world::ReachModel{};
  trace::TraceRecord r;
  std::size_t samples = 0, far = 0, first_sample_line = 0;
  std::optional<trace::TraceRecord> first_far;
  std::vector<double> dts;  // s, between consecutive samples
  while (!engine.should_stop()) {
    const trace::ReadStatus status = reader->next(r);
    if (status == trace::ReadStatus::kEnd) break;
    if (status == trace::ReadStatus::kError) {
      const trace::TraceError& e = reader->error();
      trace::report(engine, sm, file, trace::problem_of(e));
      if (e.kind == trace::TraceErrorKind::kIo) break;
      continue;
    }
    if (!r.has_sample) continue;
    if (samples++ == 0)
      first_sample_line = r.line;
    else
      dts.push_back(r.dt);
    if (world::judge_scale(reach, r.position_W) == world::ScaleVerdict::kPlausible) continue;
    if (far++ == 0) first_far = r;
  }
  if (first_far) {
    const double d = (first_far->position_W - reach.base_W).norm();
    auto& diag = engine.report(
        diag::DiagId::TraceOutOfReach, source::line_range(sm, file, first_far->line),
        fmt::format("the hand is {:g} m from the arm's base, far outside its reach ({:g} m), "
                    "at {} of the trace's {} samples, first here",
                    d, reach.reach, far, samples));
    switch (world::judge_scale(reach, first_far->position_W)) {
      case world::ScaleVerdict::kCentimetres:
        diag.note(fmt::format("it looks like centimetres ({:g}/100 = {:g} m would be within reach)",
                              d, d / 100));
        break;
      case world::ScaleVerdict::kMillimetres:
        diag.note(fmt::format(
            "it looks like millimetres ({:g}/1000 = {:g} m would be within reach)", d, d / 1000));
        break;
      default:
        diag.note("is the trace recorded in another frame than the world's?");
    }
  }
  if (!dts.empty() && !engine.should_stop()) {
    auto mid = dts.begin() + static_cast<std::ptrdiff_t>(dts.size() / 2);
    std::nth_element(dts.begin(), mid, dts.end());
    const double median = *mid;
    if (median < kMinPlausiblePeriod || median > kMaxPlausiblePeriod) {
      auto& diag = engine.report(
          diag::DiagId::TraceImplausiblePeriod, source::line_range(sm, file, first_sample_line),
          fmt::format("the median time between samples is {:g} s; a teleoperation trace is "
                      "sampled every {:g} s to {:g} s",
                      median, kMinPlausiblePeriod, kMaxPlausiblePeriod));
      diag.note(median > kMaxPlausiblePeriod
                    ? "trace times are seconds: are these milliseconds?"
                    : "trace times are seconds: are samples repeated, or the times scaled?");
    }
  }
}

/// Parse + check of every input once. `fatal` holds usage/input errors (exit 2).
struct LintRun {
  std::unique_ptr<source::SourceManager> sm = std::make_unique<source::SourceManager>();
  std::unique_ptr<diag::DiagnosticEngine> engine;
  std::vector<std::pair<std::string, source::FileId>> files;  ///< every input read, by path
  std::vector<syntax::ParsedFile> parsed;  ///< the trees, kept for keep_until_exit()
  std::string fatal;
};

/// Hands the last run to the end of the process instead of freeing it: a lint ends right
/// after its report, the kernel takes the memory back at once, and freeing a large domain
/// node by node was a fifth of its lint time (clang's -disable-free does the same). The run
/// stays reachable from a static, so LeakSanitizer does not count it as a leak; a later run in
/// the same process (the tests call run_lint many times) frees the one kept before it.
void keep_until_exit(LintRun run) {
  static LintRun* kept = nullptr;  // a raw pointer: no destructor runs at exit
  delete kept;
  kept = new LintRun(std::move(run));
}

/// `stdin_text`, once set, is what '-' holds: standard input is read once, and a --fix pass
/// lints its fixed text again.
LintRun lint_once(const std::vector<std::string>& paths, const diag::DiagOptions& diag_options,
                  std::optional<std::string>& stdin_text) {
  LintRun run;
  run.engine = std::make_unique<diag::DiagnosticEngine>(diag_options);
  for (const std::string& path : paths) {
    if (path == "-" && stdin_text) {
      run.files.emplace_back(path, run.sm->add_buffer("<stdin>", *stdin_text));
      continue;
    }
    source::ReadResult r = run.sm->read_file(path);
    if (r.ok() && path == "-") stdin_text = std::string(run.sm->text(r.file));
    if (!r.ok()) {
      run.fatal += fmt::format("mdesc: error: cannot read '{}': {}\n", path, r.message);
      continue;
    }
    run.files.emplace_back(path, r.file);
  }
  if (!run.fatal.empty()) return run;

  const source::SourceManager& sm = *run.sm;
  diag::DiagnosticEngine& engine = *run.engine;
  if (world::is_json_world(sm.text(run.files[0].second))) {
    run.fatal += fmt::format(
        "mdesc: error: '{}' holds a JSON world, not a domain: give the domain first\n", paths[0]);
    return run;
  }
  // Parsed and checked (unless the error limit is reached while parsing: checking what the
  // parser got would report every declaration after that point as missing or unused).
  syntax::ParsedFile domain = sema::parse_and_check(sm, run.files[0].second, engine);
  if (!domain.domain && domain.problem) {
    run.fatal += fmt::format(
        "mdesc: error: '{}' holds a problem, not a domain: give the domain first\n", paths[0]);
    return run;
  }
  // Every file is checked in its turn, whatever an earlier one reported: the files were read
  // in the order given, so sorting by location reports them in that order too.
  std::optional<world::World> last_world;  // the world a trace after it is checked against
  for (std::size_t i = 1; i < run.files.size(); ++i) {
    const auto& [path, file] = run.files[i];
    if (is_trace(path, sm.text(file))) {
      if (!engine.should_stop())
        lint_trace(sm, file, path, last_world ? &*last_world : nullptr, engine);
      continue;
    }
    if (is_world_json(path) || world::is_json_world(sm.text(file))) {
      // A JSON world (by its name, or by its text as `ground` tells them apart, which is how
      // one on standard input is recognised): validated against the domain by the world
      // module (types, facts, geometry, the attributes the descriptors need, units).
      if (domain.domain && !engine.should_stop()) {
        const bool world_ok =
            world::check_world(*run.sm, *domain.domain, file, engine, &last_world);
        // Actions the world can never make applicable (MD0620), once the domain and the
        // world are sound: on a broken one every action would look dead.
        if (world_ok && last_world && !engine.has_errors())
          ground::check_applicability(*domain.domain, *last_world, engine);
      }
      continue;
    }
    syntax::ParsedFile input = syntax::parse_file(sm, file, engine);
    if (input.domain) {
      run.fatal += fmt::format(
          "mdesc: error: '{}' holds a domain: lint takes one domain, then problems or worlds\n",
          path);
      continue;
    }
    if (input.problem && domain.domain && !engine.should_stop())
      sema::check_problem(sm, *domain.domain, *input.problem, engine);
    run.parsed.push_back(std::move(input));
  }
  run.parsed.push_back(std::move(domain));
  engine.sort_by_location();
  return run;
}

/// Everything -W may name: groups, codes, names (both spellings) and "all".
std::vector<std::string> warning_names() {
  std::vector<std::string> names{"all"};
  for (const diag::DiagInfo& d : diag::all_diagnostics()) {
    if (std::find(names.begin(), names.end(), d.group) == names.end()) names.emplace_back(d.group);
    names.push_back(diag::flag_name(d.id));
  }
  return names;
}

bool names_something(std::string_view name, bool* only_errors) {
  bool any = false, all_errors = true;
  for (const diag::DiagInfo& d : diag::all_diagnostics()) {
    bool hit = name == "all" || name == d.group || diag::find_diagnostic(name) == d.id;
    if (!hit) continue;
    any = true;
    all_errors = all_errors && d.default_severity == diag::Severity::kError;
  }
  *only_errors = any && all_errors;
  return any;
}

/// Turns -W/--werror/--error-limit into engine options; usage errors and notes go to `err`.
bool diag_options_from(const LintOptions& o, diag::DiagOptions& out, std::ostream& err) {
  out.warnings_as_errors = o.werror;
  out.error_limit = o.error_limit;
  bool ok = true;
  for (const std::string& flag : o.warning_flags) {
    std::string name;
    std::vector<std::string>* list = nullptr;
    if (flag == "error") {
      out.warnings_as_errors = true;
      continue;
    }
    if (flag.rfind("no-", 0) == 0) {
      name = flag.substr(3), list = &out.disabled;
    } else if (flag.rfind("error=", 0) == 0) {
      name = flag.substr(6), list = &out.errors;
    } else {
      err << fmt::format(
          "mdesc: error: unknown -W flag '{}': write -W no-NAME, -W error=NAME or -W error\n",
          flag);
      ok = false;
      continue;
    }
    bool only_errors = false;
    if (!names_something(name, &only_errors)) {
      std::string hint;
      if (auto m = diag::closest_match(name, warning_names()))
        hint = fmt::format("; did you mean '{}'?", *m);
      err << fmt::format(
          "mdesc: error: -W {}: no diagnostic or group is called '{}'{} (see man mdesc-lint)\n",
          flag, name, hint);
      ok = false;
      continue;
    }
    if (only_errors && list == &out.disabled)
      err << fmt::format("mdesc: warning: -W {} has no effect: errors cannot be switched off\n",
                         flag);
    list->push_back(name);
  }
  return ok;
}

/// Applies the fix-its of `run` to its files (standard input's to `stdin_text`, which the
/// caller writes to standard output); reports each edit on `err`. Returns whether a file
/// changed, or an error message in `failure`.
bool apply_fixes(const LintRun& run, std::ostream& err, std::string& failure,
                 std::optional<std::string>& stdin_text) {
  bool changed = false;
  for (const auto& [path, file] : run.files) {
    diag::FixResult fixed = diag::apply_fixits(*run.sm, file, run.engine->diagnostics());
    if (!fixed.changed()) continue;
    if (path == "-")
      stdin_text = fixed.text;
    else
      failure = write_file_atomically(path, fixed.text);
    if (!failure.empty()) return changed;
    for (const diag::AppliedFix& a : fixed.applied)
      err << "mdesc: fixed " << diag::describe_fix(*run.sm, a) << '\n';
    changed = true;
  }
  return changed;
}

void report(const LintRun& run, const LintOptions& o, Io& io) {
  const auto& diags = run.engine->diagnostics();
  if (o.format == "json") {
    io.out << diag::render_json(*run.sm, diags, run.engine->dropped());
  } else if (o.format == "sarif") {
    io.out << diag::render_sarif(*run.sm, diags, {MDESC_VERSION, ""});
  } else {
    diag::TextOptions text;
    text.color = use_color(o.color, io.err_is_tty, io);
    io.err_raw(text.color) << diag::render_text(*run.sm, diags, text);
    if (std::size_t dropped = run.engine->dropped())
      io.err << fmt::format("mdesc: note: {} more error{} not shown (--error-limit {})\n", dropped,
                            dropped == 1 ? "" : "s", o.error_limit);
    io.err << diag::summary_line(run.engine->error_count(), run.engine->warning_count());
  }
}

}  // namespace

int run_lint(const LintOptions& o, Io& io) {
  std::vector<std::string> paths{o.domain};
  paths.insert(paths.end(), o.inputs.begin(), o.inputs.end());
  paths.insert(paths.end(), o.worlds.begin(), o.worlds.end());
  if (std::count(paths.begin(), paths.end(), "-") > 1) {
    io.err << "mdesc: error: standard input ('-') can be read only once\n";
    return kExitInput;
  }
  // --fix of standard input writes the fixed text to standard output (a filter, for editors),
  // so the diagnostics must go to standard error.
  const bool fix_stdin = o.fix && std::count(paths.begin(), paths.end(), "-") > 0;
  if (fix_stdin && o.format != "text") {
    io.err << "mdesc: error: --fix - writes the fixed text to standard output; --format "
           << o.format << " would write there too (use --format text, or a file)\n";
    return kExitInput;
  }
  diag::DiagOptions diag_options;
  if (!diag_options_from(o, diag_options, io.err)) return kExitInput;

  std::optional<std::string> stdin_text;
  LintRun run = lint_once(paths, diag_options, stdin_text);
  for (int pass = 0; o.fix && run.fatal.empty() && pass < kMaxFixPasses; ++pass) {
    std::string failure;
    bool changed = apply_fixes(run, io.err, failure, stdin_text);
    if (!failure.empty()) {
      io.err << "mdesc: error: " << failure << '\n';
      return kExitInput;
    }
    if (!changed) break;
    run = lint_once(paths, diag_options, stdin_text);  // report what is left, on the fixed text
  }
  if (!run.fatal.empty()) {
    io.err << run.fatal;
    return kExitInput;
  }
  if (fix_stdin && stdin_text) io.out_raw() << *stdin_text;  // the user's own text, byte-exact
  report(run, o, io);
  io.out.flush();
  const int code = run.engine->has_errors() ? kExitFindings : kExitOk;
  keep_until_exit(std::move(run));
  return code;
}

void setup_lint(CLI::App& app, RunState& state) {
  auto o = std::make_shared<LintOptions>();
  auto* sub = app.add_subcommand("lint", "Check a domain, and problems or worlds against it");
  sub->add_option("DOMAIN", o->domain, "Domain file (.pddl); '-' reads standard input")
      ->required()
      ->type_name("PDDL");
  sub->add_option("FILES", o->inputs,
                  "Problem files (.pddl) or worlds (.json) to check against the domain, and "
                  "traces (.ndjson, .jsonl, .csv) to check against the world before them")
      ->type_name("PDDL|JSON|NDJSON|CSV");
  sub->add_option("--world", o->worlds,
                  "A world or problem to check against the domain (repeatable)")
      ->type_name("JSON|PDDL")
      ->allow_extra_args(false);
  sub->add_option("--format", o->format, "text (on stderr), json or sarif (on stdout)")
      ->check(CLI::IsMember({"text", "json", "sarif"}))
      ->default_str("text");
  sub->add_flag(
      "--fix", o->fix,
      "Apply the fix-its that are certainly right, in place ('-': the fixed text to stdout)");
  sub->add_flag("--werror", o->werror, "Treat warnings as errors");
  sub->add_option("-W", o->warning_flags,
                  "no-X: switch warnings X off; error=X: make them errors (X: group, name or code)")
      ->type_name("FLAG")
      ->allow_extra_args(false);
  sub->add_option("--error-limit", o->error_limit, "Stop reporting after N errors (0: no limit)")
      ->type_name("N")
      ->check(count_check());
  add_color_option(sub, o->color);
  sub->footer(
      "Examples:\n"
      "  mdesc lint domains/kitchen.pddl\n"
      "  mdesc lint domains/kitchen.pddl problem.pddl --format sarif > lint.sarif\n"
      "  mdesc lint domains/kitchen.pddl world.json run1.trace.ndjson\n"
      "  mdesc lint --fix -W no-hygiene domains/paper-listings.pddl\n"
      "  cat domain.pddl | mdesc lint -\n"
      "  mdesc lint --fix - < domain.pddl > fixed.pddl\n"
      "\n"
      "Exit status: 0 clean (warnings allowed), 1 errors found, 2 usage error or unreadable\n"
      "input. The diagnostic codes are listed in mdesc-lint(1).");
  add_output_option(sub, o->output, "the json or sarif report");
  sub->final_callback([o, &state] {
    if (!o->output.empty() && o->output != "-" && o->format == "text") {
      state.io.err << "mdesc: error: -o writes the json or sarif report; the text diagnostics go "
                      "to standard error (give --format json or --format sarif)\n";
      state.exit_code = kExitInput;
      return;
    }
    state.exit_code =
        run_with_output(o->output, state.io, [&](Io& io) { return run_lint(*o, io); });
  });
}

}  // namespace mdesc::cli
