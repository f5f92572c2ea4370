#include "mdesc/recognize/lint.hpp"

#include <fmt/format.h>

#include <ostream>

#include "mdesc/diag/fixit.hpp"
#include "mdesc/ground/applicability.hpp"
#include "mdesc/sema/check.hpp"
#include "mdesc/syntax/parser.hpp"
#include "mdesc/trace/lint.hpp"
#include "mdesc/world/embedded_geometry.hpp"
#include "mdesc/world/world.hpp"

namespace mdesc::recognize {
namespace {

/// Bounds the --fix passes, in case two fixes disagree.
constexpr int kMaxFixPasses = 4;

/// Reads every path into the run (standard input once); false when one cannot be read.
bool read_inputs(const std::vector<std::string>& paths, LintRun& run,
                 std::optional<std::string>& stdin_text) {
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
  return run.fatal.empty();
}

/// A JSON world (by its name, or by its text as `ground` tells them apart, which is how one on
/// standard input is recognised): validated against the domain by the world module (types,
/// facts, geometry, the attributes the descriptors need, units); kept in `last_world`.
void lint_world(LintRun& run, const syntax::ParsedFile& domain, source::FileId file,
                std::optional<world::World>& last_world) {
  diag::DiagnosticEngine& engine = *run.engine;
  if (!domain.domain || engine.should_stop()) return;
  const bool world_ok = world::check_world(*run.sm, *domain.domain, file, engine, &last_world);
  // Actions the world can never make applicable (MD0620), once the domain and the world are
  // sound: on a broken one every action would look dead.
  if (world_ok && last_world && !engine.has_errors())
    ground::check_applicability(*domain.domain, *last_world, engine);
}

/// A PDDL problem that carries its geometry (a '; geometry:' block): once the problem itself
/// checked without error, the geometry is checked as a world's is (values, units, reach, the
/// attributes the descriptors need), and the world is kept for a trace after it. Only what
/// the problem's own check cannot see is reported: the issues inside the block, and those
/// about geometry; the rest (types, facts) sema has reported already.
void lint_problem_geometry(LintRun& run, const syntax::Domain& domain, source::FileId file,
                           std::optional<world::World>& last_world) {
  if (world::find_geometry_blocks(run.sm->text(file)).empty()) return;
  diag::DiagnosticEngine parsed_again;  // the problem's syntax was reported by its check
  world::LoadedWorld loaded = world::load_world(*run.sm, file, {}, parsed_again);
  if (!loaded.world) return;
  const world::DomainSymbols symbols(domain);
  world::validate_world(symbols, *loaded.world, loaded.issues);
  std::vector<world::WorldIssue> geometric;
  for (auto& issue : loaded.issues) {
    const bool in_block = issue.where.file != file && issue.where.file != source::kNoFile;
    const bool about_geometry = issue.id == diag::DiagId::WorldMissingAttribute ||
                                issue.id == diag::DiagId::WorldLikelyUnit ||
                                issue.id == diag::DiagId::WorldOutOfReach ||
                                issue.id == diag::DiagId::WorldManipulator;
    if (in_block || about_geometry) geometric.push_back(std::move(issue));
  }
  world::report_issues(*run.sm, geometric, *run.engine);
  last_world = std::move(loaded.world);
}

}  // namespace

LintRun lint_files(const std::vector<std::string>& paths, const diag::DiagOptions& diag_options,
                   std::optional<std::string>& stdin_text) {
  LintRun run;
  run.engine = std::make_unique<diag::DiagnosticEngine>(diag_options);
  if (!read_inputs(paths, run, stdin_text)) return run;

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
    if (trace::is_trace(path, sm.text(file))) {
      if (!engine.should_stop())
        trace::lint_trace(sm, file, path, last_world ? &*last_world : nullptr, engine);
      continue;
    }
    if (trace::has_extension(path, ".json") || world::is_json_world(sm.text(file))) {
      lint_world(run, domain, file, last_world);
      continue;
    }
    syntax::ParsedFile input = syntax::parse_file(sm, file, engine);
    if (input.domain) {
      run.fatal += fmt::format(
          "mdesc: error: '{}' holds a domain: lint takes one domain, then problems or worlds\n",
          path);
      continue;
    }
    if (input.problem && domain.domain && !engine.should_stop()) {
      const std::size_t errors_before = engine.error_count();
      sema::check_problem(sm, *domain.domain, *input.problem, engine);
      if (engine.error_count() == errors_before)
        lint_problem_geometry(run, *domain.domain, file, last_world);
    }
    run.parsed.push_back(std::move(input));
  }
  run.parsed.push_back(std::move(domain));
  engine.sort_by_location();
  return run;
}

bool apply_fixes(const LintRun& run, const FixWriter& write, std::ostream& log,
                 std::string& failure, std::optional<std::string>& stdin_text) {
  bool changed = false;
  for (const auto& [path, file] : run.files) {
    diag::FixResult fixed = diag::apply_fixits(*run.sm, file, run.engine->diagnostics());
    if (!fixed.changed()) continue;
    if (path == "-")
      stdin_text = fixed.text;
    else
      failure = write(path, fixed.text);
    if (!failure.empty()) return changed;
    for (const diag::AppliedFix& a : fixed.applied)
      log << "mdesc: fixed " << diag::describe_fix(*run.sm, a) << '\n';
    changed = true;
  }
  return changed;
}

LintRun lint_and_fix(const std::vector<std::string>& paths, const diag::DiagOptions& diag_options,
                     bool fix, const FixWriter& write, std::ostream& log, std::string& failure,
                     std::optional<std::string>& stdin_text) {
  LintRun run = lint_files(paths, diag_options, stdin_text);
  for (int pass = 0; fix && run.fatal.empty() && pass < kMaxFixPasses; ++pass) {
    const bool changed = apply_fixes(run, write, log, failure, stdin_text);
    if (!failure.empty() || !changed) break;
    run = lint_files(paths, diag_options, stdin_text);  // what is left, on the fixed text
  }
  return run;
}

}  // namespace mdesc::recognize
