// Recovery from one missing or one extra ')' (docs/lint.md, "Recovery from unbalanced
// parentheses"): every ')' of domains/kitchen.pddl removed, and a ')' inserted at every token
// boundary, each its own case. Each must give exactly one error, on the line of the removed or
// inserted ')', a fix-it only when applying it gives a file that lints clean, and the actions
// before and after still checked (two deliberate mistakes elsewhere are still reported).

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <map>
#include <string>
#include <vector>

#include "mdesc/diag/diagnostic.hpp"
#include "mdesc/diag/fixit.hpp"
#include "mdesc/diag/render.hpp"
#include "mdesc/sema/check.hpp"
#include "mdesc/source/source.hpp"
#include "mdesc/syntax/format.hpp"
#include "mdesc/syntax/parser.hpp"
#include "support/files.hpp"
#include "support/paths.hpp"

namespace mdesc::testing {
namespace {

struct Linted {
  std::vector<diag::Diagnostic> errors, warnings;
  std::string fixed;  ///< the text with every fix-it applied
  bool has_fixit = false;
  std::string rendered;
};

Linted lint(const std::string& text) {
  source::SourceManager sm;
  const source::FileId id = sm.add_buffer("kitchen.pddl", text);
  diag::DiagnosticEngine engine;
  (void)sema::parse_and_check(sm, id, engine);
  engine.sort_by_location();
  Linted out;
  for (const diag::Diagnostic& d : engine.diagnostics()) {
    (d.severity == diag::Severity::kError ? out.errors : out.warnings).push_back(d);
    out.has_fixit = out.has_fixit || !d.fixits.empty();
  }
  out.fixed = diag::apply_fixits(sm, id, engine.diagnostics()).text;
  out.rendered = diag::render_text(sm, engine.diagnostics(), {});
  return out;
}

std::uint32_t line_at(const std::string& text, std::size_t offset) {
  std::uint32_t line = 1;
  for (std::size_t k = 0; k < offset && k < text.size(); ++k) line += text[k] == '\n';
  return line;
}

std::string kitchen() {
  auto text = read_text(source_dir() / "domains" / "kitchen.pddl");
  EXPECT_TRUE(text);
  return text.value_or("");
}

/// Offsets of the tokens of `text` (comments left out).
std::vector<std::pair<std::size_t, std::size_t>> token_spans(const std::string& text) {
  std::vector<std::pair<std::size_t, std::size_t>> out;
  for (std::string_view tok : syntax::pddl_tokens(text))
    out.emplace_back(static_cast<std::size_t>(tok.data() - text.data()),
                     static_cast<std::size_t>(tok.data() - text.data()) + tok.size());
  return out;
}

/// Replaces the first `what` in `text` after `after` by `with`.
std::string replace_after(std::string text, std::string_view after, std::string_view what,
                          std::string_view with) {
  const std::size_t a = text.find(after);
  const std::size_t at = text.find(what, a);
  EXPECT_NE(a, std::string::npos);
  EXPECT_NE(at, std::string::npos);
  // (Concatenated rather than replace(): GCC 12 warns about replace() here, -Wrestrict.)
  return text.substr(0, at) + std::string(with) + text.substr(at + what.size());
}

/// The figures of one sweep, printed at the end so that a change in them is visible.
struct Tally {
  int cases = 0, with_fixit = 0, fixit_restores_original = 0, declarations_unsure = 0;
};

/// One case: exactly one paren error on `line` (besides `also`, errors that must stay), no
/// warning, and a fix-it only if applying it lints clean (but for `also`).
void check_case(const std::string& text, std::uint32_t line, const std::string& what,
                const std::vector<std::uint32_t>& also, const std::string& original, Tally& tally) {
  const Linted l = lint(text);
  ++tally.cases;
  std::vector<const diag::Diagnostic*> paren;
  std::vector<std::uint32_t> other_lines;
  for (const diag::Diagnostic& d : l.errors) {
    if (d.id == diag::DiagId::UnbalancedOpen || d.id == diag::DiagId::UnbalancedClose)
      paren.push_back(&d);
    else
      other_lines.push_back(line_at(text, d.range.begin));
  }
  ASSERT_EQ(paren.size(), 1u) << what << "\n" << l.rendered;
  EXPECT_EQ(line_at(text, paren[0]->range.begin), line) << what << "\n" << l.rendered;
  // A declaration section the layout could not repair for certain (no fix-it) hides what
  // the actions say about names, arities and attributes (docs/lint.md): there only the paren
  // error is left, and that is all that can be required.
  const bool declarations_unsure =
      paren[0]->fixits.empty() && paren[0]->range.begin < text.find("(:action");
  if (!(declarations_unsure && other_lines.empty())) {
    EXPECT_EQ(other_lines, also) << what << ": other errors\n" << l.rendered;
  }
  tally.declarations_unsure += declarations_unsure;
  EXPECT_TRUE(l.warnings.empty()) << what << "\n" << l.rendered;
  if (!paren[0]->fixits.empty()) {
    ++tally.with_fixit;
    const Linted again = lint(l.fixed);
    EXPECT_EQ(again.errors.size(), also.size()) << what << ": after the fix-it\n" << again.rendered;
    EXPECT_TRUE(again.warnings.empty()) << what << ": after the fix-it\n" << again.rendered;
    tally.fixit_restores_original += l.fixed == original;
  }
}

/// Both sweeps over `base`; `mistakes` are the lines of errors `base` has on its own, and
/// `ranges` the byte ranges (an action each) a mistake lies in: a case whose paren is inside
/// one of them may hide that mistake, which is then not required.
void sweep(const std::string& base, const std::vector<std::pair<std::size_t, std::size_t>>& ranges,
           const std::vector<std::uint32_t>& mistakes, Tally& removed, Tally& inserted) {
  auto expected_also = [&](std::size_t at) {
    std::vector<std::uint32_t> also;
    for (std::size_t k = 0; k < mistakes.size(); ++k)
      if (at < ranges[k].first || at >= ranges[k].second) also.push_back(mistakes[k]);
    return also;
  };
  const auto tokens = token_spans(base);
  for (const auto& [b, e] : tokens) {
    if (base[b] != ')') continue;
    const std::string text = base.substr(0, b) + base.substr(b + 1);
    const auto also = expected_also(b);
    if (also.size() != mistakes.size()) continue;  // its own action's mistake may change
    check_case(text, line_at(base, b),
               fmt::format("')' at offset {} (line {}) removed", b, line_at(base, b)), also, base,
               removed);
  }
  std::vector<std::size_t> boundaries{tokens.front().first};
  for (const auto& [b, e] : tokens) boundaries.push_back(e);
  for (std::size_t at : boundaries) {
    const std::string text = base.substr(0, at) + ")" + base.substr(at);
    const auto also = expected_also(at);
    if (also.size() != mistakes.size()) continue;
    check_case(text, line_at(base, at),
               fmt::format("')' inserted at offset {} (line {})", at, line_at(base, at)), also,
               base, inserted);
  }
}

TEST(SyntaxRecovery, EveryMissingOrExtraParenOfKitchenIsOneError) {
  const std::string base = kitchen();
  ASSERT_TRUE(lint(base).errors.empty());
  Tally removed, inserted;
  sweep(base, {}, {}, removed, inserted);
  EXPECT_EQ(removed.cases, 64);  // every ')' of the file
  EXPECT_GT(inserted.cases, 350);
  // The figures of docs/lint.md: most removals and a third of the insertions are certain
  // from the layout alone, and every fix-it gives back the file byte for byte.
  EXPECT_GE(removed.with_fixit, 40);
  EXPECT_GE(inserted.with_fixit, 120);
  EXPECT_EQ(removed.fixit_restores_original, removed.with_fixit);
  EXPECT_EQ(inserted.fixit_restores_original, inserted.with_fixit);
  std::cout << fmt::format(
      "[recovery] removed ')': {} cases, {} with a fix-it ({} give back the file byte for byte); "
      "inserted ')': {} cases, {} with a fix-it ({} byte for byte)\n",
      removed.cases, removed.with_fixit, removed.fixit_restores_original, inserted.cases,
      inserted.with_fixit, inserted.fixit_restores_original);
}

TEST(SyntaxRecovery, TheRestOfTheFileIsStillChecked) {
  // Two unrelated mistakes, in the first and the last action: each must still be reported,
  // whatever ')' goes missing or is added elsewhere.
  std::string base = replace_after(kitchen(), "(:action pick", "(free ?m)", "(fre ?m)");
  base = replace_after(base, "(:action pour", "(not (empty ?c))", "(not (emty ?c))");
  const Linted plain = lint(base);
  ASSERT_EQ(plain.errors.size(), 2u) << plain.rendered;
  std::vector<std::uint32_t> mistakes;
  for (const diag::Diagnostic& d : plain.errors) mistakes.push_back(line_at(base, d.range.begin));
  // The byte ranges of the actions that hold them: from "(:action X" to the next action or
  // the end.
  const std::size_t pick = base.find("(:action pick"), place = base.find("(:action place");
  const std::size_t pour = base.find("(:action pour");
  Tally removed, inserted;
  sweep(base, {{pick, place}, {pour, base.size()}}, mistakes, removed, inserted);
  EXPECT_GT(removed.cases, 30);
  EXPECT_GT(inserted.cases, 200);
  std::cout << fmt::format(
      "[recovery] with two mistakes elsewhere: {} + {} cases, {} + {} in unsure declarations\n",
      removed.cases, inserted.cases, removed.declarations_unsure, inserted.declarations_unsure);
}

TEST(SyntaxRecovery, ProblemsRecoverToo) {
  const std::string problem =
      "(define (problem p) (:domain kitchen)\n"
      "  (:objects sponge1 - sponge table1 - table jaco - manipulator)\n"
      "  (:init (free jaco)\n"
      "         (on sponge1 table1)\n"
      "  (:goal (clean table1)))\n";
  source::SourceManager sm;
  const source::FileId id = sm.add_buffer("p.pddl", problem);
  diag::DiagnosticEngine engine;
  const syntax::ParsedFile f = syntax::parse_file(sm, id, engine);
  ASSERT_EQ(engine.diagnostics().size(), 1u) << diag::render_text(sm, engine.diagnostics(), {});
  const diag::Diagnostic& d = engine.diagnostics()[0];
  EXPECT_EQ(d.id, diag::DiagId::UnbalancedOpen);
  EXPECT_EQ(sm.line_col(d.range.start()).line, 4u);
  ASSERT_EQ(d.fixits.size(), 1u);
  ASSERT_TRUE(f.problem);
  EXPECT_EQ(f.problem->init.size(), 2u);
  EXPECT_TRUE(f.problem->goal);
}

}  // namespace
}  // namespace mdesc::testing
