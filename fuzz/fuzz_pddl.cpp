// libFuzzer harness: the library path of `mdesc lint` on arbitrary bytes.
//
// The input is a domain file, optionally followed by kProblemSeparator and a problem file, so
// that the fuzzer reaches check_problem with a domain it has mutated too. Each run parses,
// checks, sorts, renders text and JSON, applies the fix-its and (sampled) parses the fixed text
// again.
// Beyond "no crash, no leak, no hang" it checks what must hold for every input: the JSON
// rendering is valid JSON, and applying fix-its keeps the file readable. One input in
// kBesideOneIn (by hash, fuzz::sampled) is also checked beside the parser on a second thread
// and compared with the one-thread path; one in kSarifOneIn is rendered as SARIF, which must be
// valid JSON. They cost a thread start and a second lint, or a large document: sampled, the
// harness runs several times as many inputs (docs/hardening.md).

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <string_view>

#include "fuzz_support.hpp"
#include "mdesc/diag/diagnostic.hpp"
#include "mdesc/diag/fixit.hpp"
#include "mdesc/diag/render.hpp"
#include "mdesc/sema/check.hpp"
#include "mdesc/source/source.hpp"
#include "mdesc/syntax/parser.hpp"

namespace {

using namespace mdesc;

constexpr std::size_t kBesideOneIn = 8;
// A SARIF document holds the whole rule table (every code of diagnostics.def): at one input in
// 32 it was 8 % of the time under ASan.
constexpr std::size_t kSarifOneIn = 128;
// A mutated domain can hold hundreds of errors, and rendering them (text and JSON, 40 times
// the input's size) was most of the harness's time. Fifteen inputs in sixteen are linted as
// `mdesc lint --error-limit 32` does, which also reaches the limit's own paths (should_stop,
// the dropped count); one in kUnlimitedOneIn reports everything.
constexpr std::size_t kUnlimitedOneIn = 16;
constexpr std::size_t kErrorLimit = 32;
// Each diagnostic is rendered on its own (its snippet, labels, notes, fix-its), and rendering
// was still half of the time with the limit: the limited inputs render a window of
// kRenderWindow consecutive diagnostics, starting where the input's hash says, so that over
// the mutations of one input every diagnostic of it is rendered; unlimited ones render all.
constexpr std::size_t kRenderWindow = 6;
// Every input's fix-its are applied and described; the fixed text is parsed and checked again
// for one input in kRelintOneIn. That second lint is another parse of a text the mutator
// could have made, and run on every input it was a fifth of the harness's time.
constexpr std::size_t kRelintOneIn = 4;

/// Two diagnostics say the same thing at the same places (what their renderings would show).
bool same_diagnostic(const diag::Diagnostic& a, const diag::Diagnostic& b) {
  auto same_parts = [](const auto& x, const auto& y, auto text) {
    return std::equal(x.begin(), x.end(), y.begin(), y.end(), [&](const auto& p, const auto& q) {
      return p.range == q.range && text(p) == text(q);
    });
  };
  return a.id == b.id && a.severity == b.severity && a.range == b.range && a.message == b.message &&
         same_parts(a.labels, b.labels, [](const diag::Label& l) { return l.message; }) &&
         same_parts(a.notes, b.notes, [](const diag::Note& n) { return n.message; }) &&
         same_parts(a.fixits, b.fixits, [](const diag::FixIt& f) { return f.replacement; });
}

std::span<const diag::Diagnostic> render_window(std::span<const diag::Diagnostic> all, bool whole,
                                                std::size_t hash) {
  if (whole || all.size() <= kRenderWindow) return all;
  return all.subspan(hash % (all.size() - kRenderWindow + 1), kRenderWindow);
}

void lint_text(std::string_view domain_text, std::string_view problem_text, bool with_problem,
               bool beside, bool sarif, bool unlimited, bool relint) {
  source::SourceManager sm;
  diag::DiagOptions diag_options;
  if (!unlimited) diag_options.error_limit = kErrorLimit;
  diag::DiagnosticEngine engine(diag_options);
  source::FileId domain_file = sm.add_buffer("domain.pddl", std::string(domain_text));
  // What lint runs; sampled, with the check beside the parser whatever the size of the input.
  sema::CheckOptions options;
  if (beside) options.parallel_from_bytes = 0;
  syntax::ParsedFile domain = sema::parse_and_check(sm, domain_file, engine, options);
  if (beside) {
    // Against the one-thread path: the same findings in the same order.
    diag::DiagnosticEngine alone(diag_options);
    syntax::ParsedFile again = syntax::parse_file(sm, domain_file, alone);
    if (again.domain && !alone.should_stop()) sema::check_domain(sm, *again.domain, alone);
    fuzz::require(
        std::equal(alone.diagnostics().begin(), alone.diagnostics().end(),
                   engine.diagnostics().begin(), engine.diagnostics().end(), same_diagnostic),
        "parse_and_check found other things than parse_file + check_domain");
  }
  if (with_problem) {
    source::FileId problem_file = sm.add_buffer("problem.pddl", std::string(problem_text));
    syntax::ParsedFile problem = syntax::parse_file(sm, problem_file, engine);
    if (problem.problem && domain.domain && !engine.should_stop())
      sema::check_problem(sm, *domain.domain, *problem.problem, engine);
  }
  engine.sort_by_location();
  const auto& diags = engine.diagnostics();
  const std::size_t hash = std::hash<std::string_view>{}(domain_text);
  const std::span<const diag::Diagnostic> shown = render_window(diags, unlimited, hash);

  diag::TextOptions text;
  text.color = (domain_text.size() & 1) != 0;  // both renderings, chosen by the input
  fuzz::consume(diag::render_text(sm, shown, text));
  // The machine formats are for other programs: they must parse whatever the input held.
  fuzz::require(fuzz::is_valid_json(diag::render_json(sm, shown, engine.dropped())),
                "render_json produced invalid JSON");
  if (sarif)
    fuzz::require(fuzz::is_valid_json(diag::render_sarif(sm, shown, {"0.0.0", ""})),
                  "render_sarif produced invalid JSON");

  for (source::FileId file = 1; file <= sm.file_count(); ++file) {
    diag::FixResult fixed = diag::apply_fixits(sm, file, diags);
    for (const diag::AppliedFix& a : fixed.applied) fuzz::consume(diag::describe_fix(sm, a));
    if (!fixed.changed() || !relint) continue;
    // What --fix writes is linted again; it must be as readable as the original.
    source::SourceManager sm2;
    diag::DiagnosticEngine engine2;
    syntax::ParsedFile again =
        syntax::parse_file(sm2, sm2.add_buffer("fixed.pddl", fixed.text), engine2);
    if (again.domain && !engine2.should_stop()) sema::check_domain(sm2, *again.domain, engine2);
    fuzz::consume(diag::render_text(sm2, render_window(engine2.diagnostics(), unlimited, hash)));
  }
}

}  // namespace

void mdesc::fuzz::one_pddl_input(std::string_view input) {
  auto [domain, problem, with_problem] = split_pair(input);
  lint_text(domain, problem, with_problem, sampled(input, kBesideOneIn),
            sampled(input, kSarifOneIn), sampled(input, kUnlimitedOneIn, 1),
            sampled(input, kRelintOneIn, 2));
}

#ifndef MDESC_FUZZ_REPLAY
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  mdesc::fuzz::one_pddl_input(std::string_view(reinterpret_cast<const char*>(data), size));
  return 0;
}
#endif
