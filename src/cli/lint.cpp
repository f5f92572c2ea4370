// `mdesc lint DOMAIN [PROBLEM|WORLD]...`: parse and check a domain and, against it, problem
// files and worlds; report diagnostics as text, JSON or SARIF; optionally apply fix-its. The
// checks are recognize/lint.hpp, the -W flags diag/warning_flags.hpp.

#include "mdesc/recognize/lint.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <ostream>

#include "commands.hpp"
#include "mdesc/diag/render.hpp"
#include "mdesc/diag/warning_flags.hpp"
#include "subcommand.hpp"

namespace mdesc::cli {
namespace {

struct LintOptions {
  std::string domain;               ///< path, or "-" for stdin
  std::vector<std::string> inputs;  ///< problems (.pddl) and worlds (.json)
  std::vector<std::string> worlds;  ///< --world, same kinds as `inputs`
  std::string format = "text";      ///< text | json | sarif
  bool fix = false;
  bool werror = false;
  std::vector<std::string> warning_flags;  ///< -W values: no-X, error=X, error
  std::size_t error_limit = 0;             ///< 0: no limit
  ColorMode color = ColorMode::kAuto;
  std::string output;  ///< -o: the JSON or SARIF report to this file
};

/// Hands the last run to the end of the process instead of freeing it: a lint ends right
/// after its report, the kernel takes the memory back at once, and freeing a large domain
/// node by node was a fifth of its lint time (clang's -disable-free does the same). The run
/// stays reachable from a static, so LeakSanitizer does not count it as a leak; a later run in
/// the same process (the tests call run_lint many times) frees the one kept before it.
void keep_until_exit(recognize::LintRun run) {
  static recognize::LintRun* kept = nullptr;  // a raw pointer: no destructor runs at exit
  delete kept;
  kept = new recognize::LintRun(std::move(run));
}

void report(const recognize::LintRun& run, const LintOptions& o, Io& io) {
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

/// Exit codes: 0 clean (warnings allowed), 1 errors found, 2 usage or unreadable input.
int run_lint(const LintOptions& o, Io& io) {
  if (!o.output.empty() && o.output != "-" && o.format == "text")
    return input_error(io,
                       "-o writes the json or sarif report; the text diagnostics go to standard "
                       "error (give --format json or --format sarif)");
  std::vector<std::string> paths{o.domain};
  paths.insert(paths.end(), o.inputs.begin(), o.inputs.end());
  paths.insert(paths.end(), o.worlds.begin(), o.worlds.end());
  if (std::count(paths.begin(), paths.end(), "-") > 1)
    return input_error(io, "standard input ('-') can be read only once");
  // --fix of standard input writes the fixed text to standard output (a filter, for editors),
  // so the diagnostics must go to standard error.
  const bool fix_stdin = o.fix && std::count(paths.begin(), paths.end(), "-") > 0;
  if (fix_stdin && o.format != "text")
    return input_error(io, fmt::format("--fix - writes the fixed text to standard output; --format "
                                       "{} would write there too (use --format text, or a file)",
                                       o.format));
  diag::DiagOptions diag_options;
  diag_options.warnings_as_errors = o.werror;
  diag_options.error_limit = o.error_limit;
  if (!diag::apply_warning_flags(o.warning_flags, diag_options, io.err)) return kExitInput;

  std::optional<std::string> stdin_text;
  auto run = recognize::lint_and_fix(paths, diag_options, o.fix, recognize::write_fixed_file,
                                     io.err, stdin_text);
  if (!run) return input_error(io, run.error());
  if (fix_stdin && stdin_text) io.out_raw() << *stdin_text;  // the user's own text, byte-exact
  report(*run, o, io);
  io.out.flush();
  const int code = run->engine->has_errors() ? kExitFindings : kExitOk;
  keep_until_exit(std::move(run).value());
  return code;
}

}  // namespace

void setup_lint(CLI::App& app, RunState& state) {
  auto [o, sub] = add_subcommand<LintOptions>(app, "lint");
  add_pddl_argument(sub, "DOMAIN", o->domain, "Domain file (.pddl)");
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
  finish_subcommand(sub, state, o->output, "the json or sarif report",
                    [o](Io& io) { return run_lint(*o, io); });
}

}  // namespace mdesc::cli
