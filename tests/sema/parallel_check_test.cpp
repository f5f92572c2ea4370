// parse_and_check against parse_file + check_domain: the same findings in the same order,
// whether the check ran beside the parser or after it.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "mdesc/diag/render.hpp"
#include "mdesc/sema/check.hpp"
#include "mdesc/syntax/parser.hpp"
#include "support/files.hpp"
#include "support/paths.hpp"

namespace mdesc::sema {
namespace {

struct Outcome {
  std::string json;  // every diagnostic in report order, with notes, labels and fix-its
  bool checked_beside = false;
  std::size_t actions = 0;
};

Outcome one_thread(const std::string& text, const diag::DiagOptions& options = {}) {
  source::SourceManager sm;
  diag::DiagnosticEngine diags(options);
  const auto file = sm.add_buffer("d.pddl", text);
  syntax::ParsedFile parsed = syntax::parse_file(sm, file, diags);
  if (parsed.domain && !diags.should_stop()) check_domain(sm, *parsed.domain, diags);
  return {diag::render_json(sm, diags.diagnostics(), diags.dropped()), false,
          parsed.domain ? parsed.domain->actions.size() : 0};
}

CheckOptions always_beside() {
  CheckOptions o;
  o.parallel_from_bytes = 0;
  return o;
}

Outcome side_by_side(const std::string& text, CheckOptions check = always_beside(),
                     const diag::DiagOptions& options = {}) {
  source::SourceManager sm;
  diag::DiagnosticEngine diags(options);
  const auto file = sm.add_buffer("d.pddl", text);
  Outcome out;
  syntax::ParsedFile parsed = parse_and_check(sm, file, diags, check, &out.checked_beside);
  out.json = diag::render_json(sm, diags.diagnostics(), diags.dropped());
  out.actions = parsed.domain ? parsed.domain->actions.size() : 0;
  return out;
}

// A domain with a mistake of most kinds every few actions, so that the findings of both
// threads (tables, checks, duplicate actions, requirements, unused declarations) interleave.
std::string flawed_domain(int actions) {
  std::string s = "(define (domain flawed)\n  (:requirements :strips :typing)\n  (:types";
  for (int t = 0; t < 20; ++t) s += fmt::format(" t{}", t);
  s += " - object cup - thing)\n  (:predicates";
  for (int p = 0; p < 400; ++p)
    s += fmt::format("\n    (p{} ?a - t{} ?b - t{})", p, p % 20, (p + 3) % 20);
  s += "\n    (p7 ?a - t1))\n  (:attributes";
  for (int t = 0; t < 20; ++t) s += fmt::format("\n    (axis-{} ?o - t{}) - line", t, t);
  s += ")\n";
  for (int a = 0; a < actions; ++a) {
    const int p = a % 400;
    std::string pre = fmt::format("(p{} ?x ?y)", p);
    if (a % 7 == 0) pre = fmt::format("(and {} (q{} ?x))", pre, a);               // undeclared
    if (a % 11 == 0) pre = fmt::format("(and {} (p{} ?x))", pre, (p + 1) % 400);  // arity
    if (a % 17 == 0) pre = fmt::format("(and {} (p{} ?y ?x))", pre, p);           // types
    if (a % 19 == 0) pre = fmt::format("(forall (?z - t0) {})", pre);             // requirement
    std::string motion = fmt::format("(direction-of ?x axis-{})", p % 20);
    if (a % 13 == 0) motion = "(directoin-of ?x axis-0)";                       // did you mean
    if (a % 23 == 0) motion = fmt::format("(parallel-to ?w axis-{})", p % 20);  // unbound
    const std::string name = a % 29 == 5 ? "dup" : fmt::format("act{}", a);     // duplicates
    s += fmt::format(
        "  (:action {}\n    :parameters (?x - t{} ?y - t{}{})\n    :precondition {}\n"
        "    :effect (not (p{} ?x ?y))\n    :motion {})\n",
        name, p % 20, (p + 3) % 20, a % 5 == 0 ? " ?unused - t2" : "", pre, p, motion);
  }
  return s + ")\n";
}

TEST(ParseAndCheck, BundledDomainsAndEveryDiagnosticsCase) {
  std::vector<std::filesystem::path> files = testing::pddl_files(testing::source_dir() / "domains");
  for (const auto& f : testing::pddl_files(testing::source_dir() / "tests/diagnostics"))
    files.push_back(f);
  ASSERT_GT(files.size(), 30u);
  std::size_t beside = 0;
  for (const auto& f : files) {
    const std::string text = testing::read_text(f).value_or("");
    const Outcome a = one_thread(text), b = side_by_side(text);
    EXPECT_EQ(a.json, b.json) << f;
    EXPECT_EQ(a.actions, b.actions) << f;
    beside += b.checked_beside;
  }
  // Most of them declare before their actions; the test must not pass by never overlapping.
  EXPECT_GT(beside, files.size() / 2);
}

TEST(ParseAndCheck, TheIpcCorpus) {
  auto corpus = testing::ipc_corpus();
  if (!corpus) GTEST_SKIP() << "MDESC_SHARED_DIR is not set or has no corpus/ipc";
  std::size_t domains = 0;
  for (const auto& f : testing::pddl_files(*corpus)) {
    const std::string text = testing::read_text(f).value_or("");
    const Outcome a = one_thread(text), b = side_by_side(text);
    EXPECT_EQ(a.json, b.json) << f;
    domains += b.checked_beside;
  }
  EXPECT_GT(domains, 20u);
}

TEST(ParseAndCheck, ALargeFlawedDomainOverlapsAndFindsTheSame) {
  const std::string text = flawed_domain(3000);
  ASSERT_GT(text.size(), CheckOptions{}.parallel_from_bytes) << "the default threshold applies";
  const Outcome a = one_thread(text);
  const Outcome b = side_by_side(text, CheckOptions{});
  EXPECT_TRUE(b.checked_beside);
  EXPECT_EQ(b.actions, 3000u);
  EXPECT_EQ(a.json, b.json);
  for (const char* code : {"MD0200", "MD0204", "MD0205", "MD0107", "MD0206", "MD0300", "MD0400"})
    EXPECT_NE(b.json.find(code), std::string::npos) << code << " was not exercised";
}

// The model each path hands back: built once, over the domain it returns, with every action
// indexed (the parallel check indexes them only once the parser is done).
struct ModelOutcome {
  std::size_t models_built = 0;
  bool checked_beside = false;
  bool views_the_domain = false;
  std::size_t actions = 0, predicates = 0, motion_calls_of_last = 0;
  bool finds_the_last = false;
};

ModelOutcome model_of(const std::string& text, const CheckOptions& check) {
  source::SourceManager sm;
  diag::DiagnosticEngine diags;
  const std::size_t before = DomainModel::models_built();
  ModelOutcome out;
  CheckedFile checked =
      parse_and_check_model(sm, sm.add_buffer("d.pddl", text), diags, check, &out.checked_beside);
  out.models_built = DomainModel::models_built() - before;
  if (!checked.model || !checked.parsed.domain) return out;
  const DomainModel& m = *checked.model;
  const syntax::Domain& domain = *checked.parsed.domain;
  out.views_the_domain = &m.domain() == &domain;
  out.actions = domain.actions.size();
  out.predicates = m.predicates().size();
  const syntax::Action& last = domain.actions.back();
  out.finds_the_last = m.find_action(last.name.key()) == &last;
  out.motion_calls_of_last = m.motion_calls(domain.actions.size() - 1).size();
  return out;
}

TEST(ParseAndCheck, HandsBackTheOneModelItCheckedWith) {
  const std::string text = flawed_domain(3000);
  CheckOptions one_thread_only;
  one_thread_only.parallel_from_bytes = text.size() + 1;
  const ModelOutcome a = model_of(text, one_thread_only), b = model_of(text, CheckOptions{});
  EXPECT_FALSE(a.checked_beside);
  EXPECT_TRUE(b.checked_beside);
  for (const ModelOutcome& o : {a, b}) {
    EXPECT_EQ(o.models_built, 1u) << "beside: " << o.checked_beside;
    EXPECT_TRUE(o.views_the_domain);
    EXPECT_TRUE(o.finds_the_last);
    EXPECT_EQ(o.actions, 3000u);
    EXPECT_EQ(o.motion_calls_of_last, 1u);
  }
  EXPECT_EQ(a.predicates, b.predicates);
  EXPECT_GT(a.predicates, 300u);

  // No domain, no model: a problem, or a domain the error limit stopped while parsing.
  source::SourceManager sm;
  diag::DiagnosticEngine diags;
  EXPECT_FALSE(
      parse_and_check_model(sm, sm.add_buffer("p.pddl", "(define (problem p) (:domain d))"), diags)
          .model);
  diag::DiagOptions limited;
  limited.error_limit = 1;
  diag::DiagnosticEngine stopped(limited);
  const CheckedFile broken = parse_and_check_model(
      sm, sm.add_buffer("d.pddl", "(define (domain d) (:predicates (p) ) ) )"), stopped);
  EXPECT_TRUE(broken.parsed.domain);
  EXPECT_FALSE(broken.model);
}

TEST(ParseAndCheck, ADeclarationAfterAnActionStopsTheOverlap) {
  // The second thread has started on the first action when (:predicates ...) arrives.
  std::string text = flawed_domain(300);
  text.insert(text.rfind(')'),
              "  (:constants c1 c2 - t1)\n  (:action late :parameters (?x)"
              " :precondition (p0 ?x c1) :effect (p0 c2 ?x))\n");
  const Outcome a = one_thread(text), b = side_by_side(text);
  EXPECT_FALSE(b.checked_beside);
  EXPECT_EQ(a.json, b.json);
  EXPECT_EQ(b.actions, 301u);
}

TEST(ParseAndCheck, SmallFilesProblemsAndErrorLimitsStayOnOneThread) {
  const std::string small = flawed_domain(3);
  EXPECT_FALSE(side_by_side(small, CheckOptions{}).checked_beside);
  const std::string problem =
      "(define (problem p) (:domain flawed) (:objects a - t0) (:init) (:goal (and)))";
  const Outcome p = side_by_side(problem);
  EXPECT_FALSE(p.checked_beside);
  EXPECT_EQ(one_thread(problem).json, p.json);
  diag::DiagOptions limited;
  limited.error_limit = 5;
  const std::string big = flawed_domain(400);
  const Outcome l = side_by_side(big, always_beside(), limited);
  EXPECT_FALSE(l.checked_beside) << "the limit needs the one-thread order of findings";
  EXPECT_EQ(one_thread(big, limited).json, l.json);
}

TEST(ParseAndCheck, NotADefinitionAfterActionsWereAnnounced) {
  // The head is fine and actions arrive, but the file is a list of two forms: the first is the
  // domain, the second trailing input; and a file whose define head is broken after actions.
  const std::string text = flawed_domain(50) + "(extra)";
  const Outcome a = one_thread(text), b = side_by_side(text);
  EXPECT_EQ(a.json, b.json);
  const std::string unclosed = flawed_domain(50).substr(0, 5000);
  EXPECT_EQ(one_thread(unclosed).json, side_by_side(unclosed).json);
}

}  // namespace
}  // namespace mdesc::sema
