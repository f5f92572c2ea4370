#include "lint.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <memory>
#include <optional>
#include <ostream>

#include "commands.hpp"
#include "mdesc/diag/diagnostic.hpp"
#include "mdesc/diag/fixit.hpp"
#include "mdesc/diag/render.hpp"
#include "mdesc/diag/suggest.hpp"
#include "mdesc/sema/check.hpp"
#include "mdesc/source/source.hpp"
#include "mdesc/syntax/parser.hpp"
#include "mdesc/world/world.hpp"
#include "output_file.hpp"

namespace mdesc::cli {
namespace {

namespace fs = std::filesystem;

/// --fix repeats while fixing changes something, so that fix-its held back because they
/// overlapped another get their turn on the fixed text; bounded in case two fixes disagree.
constexpr int kMaxFixPasses = 4;

bool is_world_json(std::string_view path) {
  if (path.size() < 5) return false;
  std::string ext(path.substr(path.size() - 5));
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  return ext == ".json";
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
  for (std::size_t i = 1; i < run.files.size(); ++i) {
    const auto& [path, file] = run.files[i];
    if (is_world_json(path) || world::is_json_world(sm.text(file))) {
      // A JSON world (by its name, or by its text as `ground` tells them apart, which is how
      // one on standard input is recognised): validated against the domain by the world
      // module (types, facts, geometry, attributes the descriptors need, actions that can
      // never apply).
      if (domain.domain && !engine.should_stop())
        world::check_world(*run.sm, *domain.domain, file, engine);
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
  auto color = std::make_shared<std::string>("auto");
  auto* sub = app.add_subcommand("lint", "Check a domain, and problems or worlds against it");
  sub->add_option("DOMAIN", o->domain, "Domain file (.pddl); '-' reads standard input")
      ->required()
      ->type_name("PDDL");
  sub->add_option("FILES", o->inputs,
                  "Problem files (.pddl) or worlds (.json) to check against the domain")
      ->type_name("PDDL|JSON");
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
  // size_t would take "-1" as a huge limit; the check has no description, so that the help
  // text stays "N".
  sub->add_option("--error-limit", o->error_limit, "Stop reporting after N errors (0: no limit)")
      ->type_name("N")
      ->check(CLI::Validator(CLI::NonNegativeNumber).description(""));
  sub->add_option("--color", *color, "Colour the text output: auto (on a terminal), always, never")
      ->check(CLI::IsMember({"auto", "always", "never"}))
      ->default_str("auto");
  sub->footer(
      "Examples:\n"
      "  mdesc lint domains/kitchen.pddl\n"
      "  mdesc lint domains/kitchen.pddl problem.pddl --format sarif > lint.sarif\n"
      "  mdesc lint --fix -W no-hygiene domains/paper-listings.pddl\n"
      "  cat domain.pddl | mdesc lint -\n"
      "  mdesc lint --fix - < domain.pddl > fixed.pddl\n"
      "\n"
      "Exit status: 0 clean (warnings allowed), 1 errors found, 2 usage error or unreadable\n"
      "input. The diagnostic codes are listed in mdesc-lint(1).");
  sub->final_callback([o, color, &state] {
    o->color = *color == "always"  ? ColorMode::kAlways
               : *color == "never" ? ColorMode::kNever
                                   : ColorMode::kAuto;
    state.exit_code = run_lint(*o, state.io);
  });
}

}  // namespace mdesc::cli
