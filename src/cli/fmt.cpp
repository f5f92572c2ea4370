// `mdesc fmt [-i] [--check] FILE...|-`: the canonical layout of PDDL files (syntax/format.hpp),
// as clang-format: to standard output, in place (-i) or only checked (--check). The files are
// read and laid out by syntax::format_files.

#include <fmt/format.h>

#include <algorithm>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "commands.hpp"
#include "mdesc/diag/render.hpp"
#include "mdesc/source/source.hpp"
#include "mdesc/syntax/format_files.hpp"
#include "output_file.hpp"
#include "subcommand.hpp"

namespace mdesc::cli {
namespace {

struct FmtOptions {
  std::vector<std::string> files;
  bool in_place = false;
  bool check = false;
};

int run_fmt(const FmtOptions& o, Io& io) {
  if (o.in_place && o.check)
    return input_error(io, "-i rewrites the files and --check only lists them: give one");
  if (std::count(o.files.begin(), o.files.end(), "-") > 1)
    return input_error(io, "standard input ('-') can be read only once");
  if (o.in_place && std::count(o.files.begin(), o.files.end(), "-") > 0)
    return input_error(io, "-i rewrites files in place and cannot rewrite standard input");
  // Every file is read and parsed before anything is written (syntax::format_files), so
  // that one file with a syntax error leaves all of them as they were.
  source::SourceManager sm;
  const syntax::FormatFilesResult r = syntax::format_files(o.files, sm);
  if (!r.unreadable.empty()) return input_error(io, r.unreadable);
  if (!r.broken.empty()) {
    diag::TextOptions text;
    text.color = use_color(ColorMode::kAuto, io.err_is_tty, io);
    io.err_raw(text.color) << diag::render_text(sm, r.errors, text);
    for (const std::string& path : r.broken)
      io.err << fmt::format(
          "mdesc: error: '{}' has syntax errors; fmt lays out only files that read cleanly "
          "(mdesc lint --fix may repair them)\n",
          path);
    return kExitInput;
  }
  bool would_change = false;
  for (const syntax::FormattedFile& f : r.files) {
    if (o.check) {
      if (f.changes) io.out << f.path << '\n';
      would_change = would_change || f.changes;
    } else if (o.in_place) {
      if (!f.changes) continue;
      if (!write_file(io, f.path, f.text)) return kExitInput;
    } else {
      io.out_raw() << f.text;  // the user's own text, byte-exact
    }
  }
  io.out.flush();
  return o.check && would_change ? kExitFindings : kExitOk;
}

}  // namespace

void setup_fmt(CLI::App& app, RunState& state) {
  auto [o, sub] = add_subcommand<FmtOptions>(app, "fmt");
  add_pddl_argument(sub, "FILES", o->files, "Domain or problem files (.pddl)");
  sub->add_flag("-i,--in-place", o->in_place, "Rewrite the files in place (each atomically)");
  sub->add_flag("--check", o->check,
                "Change nothing: list the files whose layout would change, exit 1 if any");
  finish_subcommand(sub, state, [o](Io& io) { return run_fmt(*o, io); });
}

}  // namespace mdesc::cli
