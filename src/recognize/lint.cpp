#include "mdesc/recognize/lint.hpp"

#include <fmt/format.h>

#include <ostream>

#include "mdesc/diag/fixit.hpp"
#include "mdesc/ground/applicability.hpp"
#include "mdesc/sema/check.hpp"
#include "mdesc/shell/output_file.hpp"
#include "mdesc/syntax/parser.hpp"
#include "mdesc/trace/lint.hpp"
#include "mdesc/world/embedded_geometry.hpp"
#include "mdesc/world/symbols.hpp"
#include "mdesc/world/world.hpp"

namespace mdesc::recognize {
namespace {

/// Bounds the --fix passes, in case two fixes disagree.
constexpr int kMaxFixPasses = 4;

/// Adds `next` to what failed so far: the first failure, with each later one as a note.
void add_failure(std::optional<diag::Diagnostic>& failed, diag::Diagnostic next) {
  if (failed)
    failed->note(std::move(next.message));
  else
    failed = std::move(next);
}

/// A file that is not of the kind its place in the command line takes.
diag::Diagnostic misplaced(std::string message) {
  return diag::failure(diag::DiagId::BadOptionValue, std::move(message));
}

/// Reads every path into the run (standard input once); fails when one cannot be read.
diag::Status read_inputs(const std::vector<std::string>& paths, LintRun& run,
                         std::optional<std::string>& stdin_text) {
  std::optional<diag::Diagnostic> failed;
  for (const std::string& path : paths) {
    if (path == "-" && stdin_text) {
      run.files.emplace_back(path, run.sm->add_buffer("<stdin>", *stdin_text));
      continue;
    }
    source::ReadResult r = run.sm->read_file(path);
    if (r.ok() && path == "-") stdin_text = std::string(run.sm->text(r.file));
    if (!r.ok()) {
      add_failure(failed, diag::failure(diag::DiagId::FileUnavailable,
                                        fmt::format("cannot read '{}': {}", path, r.message)));
      continue;
    }
    run.files.emplace_back(path, r.file);
  }
  if (failed) return std::move(*failed);
  return {};
}

/// What the checks after the domain's share: the symbols of the one model of the domain (null
/// when the domain was not checked), and the world a trace after it is checked against.
struct Checks {
  LintRun& run;
  const world::DomainSymbols* symbols;
  std::optional<world::World> last_world;
};

/// A JSON world (by its name, or by its text as `ground` tells them apart, which is how one on
/// standard input is recognised): validated against the domain by the world module (types,
/// facts, geometry, the attributes the descriptors need, units); kept in `last_world`.
void lint_world(Checks& c, source::FileId file) {
  diag::DiagnosticEngine& engine = *c.run.engine;
  if (!c.symbols || engine.should_stop()) return;
  const bool world_ok = world::check_world(*c.run.sm, *c.symbols, file, engine, &c.last_world);
  // Actions the world can never make applicable (MD0620), once the domain and the world are
  // sound: on a broken one every action would look dead.
  if (world_ok && c.last_world && !engine.has_errors())
    ground::check_applicability(*c.symbols, *c.last_world, engine);
}

/// A PDDL problem that carries its geometry (a '; geometry:' block): once the problem itself
/// checked without error, the geometry is checked as a world's is (values, units, reach, the
/// attributes the descriptors need), and the world is kept for a trace after it. Only what
/// the problem's own check cannot see is reported: the issues inside the block, and those
/// about geometry; the rest (types, facts) sema has reported already.
void lint_problem_geometry(Checks& c, source::FileId file) {
  if (world::find_geometry_blocks(c.run.sm->text(file)).empty()) return;
  diag::DiagnosticEngine parsed_again;  // the problem's syntax was reported by its check
  world::LoadedWorld loaded = world::load_world(*c.run.sm, file, {}, parsed_again);
  if (!loaded.world) return;
  world::validate_world(*c.symbols, *loaded.world, loaded.issues);
  std::vector<world::WorldIssue> geometric;
  for (auto& issue : loaded.issues) {
    const bool in_block = issue.where.file != file && issue.where.file != source::kNoFile;
    const bool about_geometry = issue.id == diag::DiagId::WorldMissingAttribute ||
                                issue.id == diag::DiagId::WorldLikelyUnit ||
                                issue.id == diag::DiagId::WorldOutOfReach ||
                                issue.id == diag::DiagId::WorldManipulator;
    if (in_block || about_geometry) geometric.push_back(std::move(issue));
  }
  world::report_issues(*c.run.sm, geometric, *c.run.engine);
  c.last_world = std::move(loaded.world);
}

/// A file after the domain, checked in its turn; fails for a second domain.
diag::Status lint_input(Checks& c, const std::string& path, source::FileId file) {
  const source::SourceManager& sm = *c.run.sm;
  diag::DiagnosticEngine& engine = *c.run.engine;
  if (trace::is_trace(path, sm.text(file))) {
    if (!engine.should_stop())
      trace::lint_trace(sm, file, path, c.last_world ? &*c.last_world : nullptr, engine);
    return {};
  }
  if (trace::has_extension(path, ".json") || world::is_json_world(sm.text(file))) {
    lint_world(c, file);
    return {};
  }
  syntax::ParsedFile input = syntax::parse_file(sm, file, engine);
  if (input.domain)
    return misplaced(
        fmt::format("'{}' holds a domain: lint takes one domain, then problems or worlds", path));
  if (input.problem && c.symbols && !engine.should_stop()) {
    const std::size_t errors_before = engine.error_count();
    sema::check_problem(sm, c.symbols->model(), *input.problem, engine);
    if (engine.error_count() == errors_before) lint_problem_geometry(c, file);
  }
  c.run.parsed.push_back(std::move(input));
  return {};
}

}  // namespace

diag::Expected<LintRun> lint_files(const std::vector<std::string>& paths,
                                   const diag::DiagOptions& diag_options,
                                   std::optional<std::string>& stdin_text) {
  LintRun run;
  run.engine = std::make_unique<diag::DiagnosticEngine>(diag_options);
  if (diag::Status read = read_inputs(paths, run, stdin_text); !read)
    return std::move(read).error();

  const source::SourceManager& sm = *run.sm;
  diag::DiagnosticEngine& engine = *run.engine;
  if (world::is_json_world(sm.text(run.files[0].second)))
    return misplaced(
        fmt::format("'{}' holds a JSON world, not a domain: give the domain first", paths[0]));
  // Parsed and checked (unless the error limit is reached while parsing: checking what the
  // parser got would report every declaration after that point as missing or unused). The
  // model the check resolved is the one every later check reads.
  sema::CheckedFile domain = sema::parse_and_check_model(sm, run.files[0].second, engine);
  if (!domain.parsed.domain && domain.parsed.problem)
    return misplaced(
        fmt::format("'{}' holds a problem, not a domain: give the domain first", paths[0]));
  std::optional<world::DomainSymbols> symbols;
  if (domain.model) symbols.emplace(*domain.model);
  // Every file is checked in its turn, whatever an earlier one reported: the files were read
  // in the order given, so sorting by location reports them in that order too.
  Checks checks{run, symbols ? &*symbols : nullptr, std::nullopt};
  std::optional<diag::Diagnostic> failed;
  for (std::size_t i = 1; i < run.files.size(); ++i)
    if (diag::Status s = lint_input(checks, run.files[i].first, run.files[i].second); !s)
      add_failure(failed, std::move(s).error());
  if (failed) return std::move(*failed);
  run.parsed.push_back(std::move(domain.parsed));
  engine.sort_by_location();
  return run;
}

diag::Status write_fixed_file(const std::string& path, const std::string& text) {
  return shell::write_file_atomically(path, text);
}

diag::Expected<bool> apply_fixes(const LintRun& run, const FixWriter& write, std::ostream& log,
                                 std::optional<std::string>& stdin_text) {
  bool changed = false;
  for (const auto& [path, file] : run.files) {
    diag::FixResult fixed = diag::apply_fixits(*run.sm, file, run.engine->diagnostics());
    if (!fixed.changed()) continue;
    if (path == "-")
      stdin_text = fixed.text;
    else if (diag::Status written = write(path, fixed.text); !written)
      return std::move(written).error();
    for (const diag::AppliedFix& a : fixed.applied)
      log << "mdesc: fixed " << diag::describe_fix(*run.sm, a) << '\n';
    changed = true;
  }
  return changed;
}

diag::Expected<LintRun> lint_and_fix(const std::vector<std::string>& paths,
                                     const diag::DiagOptions& diag_options, bool fix,
                                     const FixWriter& write, std::ostream& log,
                                     std::optional<std::string>& stdin_text) {
  diag::Expected<LintRun> run = lint_files(paths, diag_options, stdin_text);
  for (int pass = 0; fix && run && pass < kMaxFixPasses; ++pass) {
    diag::Expected<bool> changed = apply_fixes(*run, write, log, stdin_text);
    if (!changed) return std::move(changed).error();
    if (!*changed) break;
    run = lint_files(paths, diag_options, stdin_text);  // what is left, on the fixed text
  }
  return run;
}

}  // namespace mdesc::recognize
