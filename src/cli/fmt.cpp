// `mdesc fmt [-i] [--check] FILE...|-`: the canonical layout of PDDL files (syntax/format.hpp),
// as clang-format: to standard output, in place (-i) or only checked (--check).

#include <fmt/format.h>

#include <algorithm>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "commands.hpp"
#include "mdesc/diag/diagnostic.hpp"
#include "mdesc/diag/render.hpp"
#include "mdesc/source/source.hpp"
#include "mdesc/syntax/format.hpp"
#include "mdesc/syntax/parser.hpp"
#include "output_file.hpp"

namespace mdesc::cli {
namespace {

struct FmtOptions {
  std::vector<std::string> files;
  bool in_place = false;
  bool check = false;
};

int run_fmt(const FmtOptions& o, Io& io) {
  if (o.in_place && o.check) {
    io.err << "mdesc: error: -i rewrites the files and --check only lists them: give one\n";
    return kExitInput;
  }
  if (std::count(o.files.begin(), o.files.end(), "-") > 1) {
    io.err << "mdesc: error: standard input ('-') can be read only once\n";
    return kExitInput;
  }
  if (o.in_place && std::count(o.files.begin(), o.files.end(), "-") > 0) {
    io.err << "mdesc: error: -i rewrites files in place and cannot rewrite standard input\n";
    return kExitInput;
  }
  // Every file is read and parsed before anything is written, so that one file with a
  // syntax error leaves all of them as they were.
  source::SourceManager sm;
  diag::DiagnosticEngine engine;
  std::vector<std::pair<std::string, std::string>> formatted;  // path, new text
  std::vector<source::FileId> ids;
  for (const std::string& path : o.files) {
    source::ReadResult r = sm.read_file(path);
    if (!r.ok()) {
      io.err << fmt::format("mdesc: error: cannot read '{}': {}\n", path, r.message);
      return kExitInput;
    }
    ids.push_back(r.file);
  }
  std::size_t errors_before = 0;
  std::vector<std::string> broken;
  for (std::size_t k = 0; k < ids.size(); ++k) {
    // Only the syntax is needed to lay a file out; a problem cannot be checked without its
    // domain, and a domain with sema errors is still laid out the same way.
    (void)syntax::parse_file(sm, ids[k], engine);
    if (engine.error_count() > errors_before) broken.push_back(o.files[k]);
    errors_before = engine.error_count();
  }
  if (!broken.empty()) {
    std::vector<diag::Diagnostic> errors;
    for (const diag::Diagnostic& d : engine.diagnostics())
      if (d.severity == diag::Severity::kError) errors.push_back(d);
    diag::TextOptions text;
    text.color = use_color(ColorMode::kAuto, io.err_is_tty, io);
    io.err_raw(text.color) << diag::render_text(sm, errors, text);
    for (const std::string& path : broken)
      io.err << fmt::format(
          "mdesc: error: '{}' has syntax errors; fmt lays out only files that read cleanly "
          "(mdesc lint --fix may repair them)\n",
          path);
    return kExitInput;
  }
  bool would_change = false;
  for (std::size_t k = 0; k < ids.size(); ++k) {
    const std::string_view before = sm.text(ids[k]);
    std::string after = syntax::format_pddl(before);
    const bool changes = after != before;
    if (o.check) {
      if (changes) io.out << o.files[k] << '\n';
      would_change = would_change || changes;
    } else if (o.in_place) {
      if (!changes) continue;
      if (std::string failure = write_file_atomically(o.files[k], after); !failure.empty()) {
        io.err << "mdesc: error: " << failure << '\n';
        return kExitInput;
      }
    } else {
      io.out_raw() << after;  // the user's own text, byte-exact
    }
  }
  io.out.flush();
  return o.check && would_change ? kExitFindings : kExitOk;
}

}  // namespace

void setup_fmt(CLI::App& app, RunState& state) {
  auto o = std::make_shared<FmtOptions>();
  auto* sub = app.add_subcommand("fmt", "Lay PDDL domains and problems out canonically");
  sub->add_option("FILES", o->files, "Domain or problem files (.pddl); '-' reads standard input")
      ->required()
      ->type_name("PDDL");
  sub->add_flag("-i,--in-place", o->in_place, "Rewrite the files in place (each atomically)");
  sub->add_flag("--check", o->check,
                "Change nothing: list the files whose layout would change, exit 1 if any");
  sub->footer(
      "Examples:\n"
      "  mdesc fmt domains/kitchen.pddl          (the canonical layout on stdout)\n"
      "  mdesc fmt -i domain.pddl problem.pddl\n"
      "  mdesc fmt --check domains/*.pddl\n"
      "\n"
      "Only whitespace changes: the tokens, and so the meaning, stay as they are; comments stay\n"
      "where they stand. A file with syntax errors is left alone (exit 2, with the errors).\n"
      "Exit status: 0 done, 1 --check found files to change, 2 usage error, unreadable input\n"
      "or syntax errors.");
  sub->final_callback([o, &state] { state.exit_code = run_fmt(*o, state.io); });
}

}  // namespace mdesc::cli
