// The canonical layout (mdesc/syntax/format.hpp): it keeps every token and comment in order,
// is idempotent, and is the layout domains/kitchen.pddl is written in. Over the whole IPC
// corpus too (skipped without MDESC_SHARED_DIR).

#include "mdesc/syntax/format.hpp"

#include <gtest/gtest.h>

#include <string>

#include "mdesc/diag/diagnostic.hpp"
#include "mdesc/source/source.hpp"
#include "mdesc/syntax/parser.hpp"
#include "support/files.hpp"
#include "support/paths.hpp"

namespace mdesc::testing {
namespace {

using syntax::format_pddl;
using syntax::pddl_tokens;

/// Same tokens and the same comments in the same order: the same meaning, and nothing lost.
void expect_same_tokens(const std::string& before, const std::string& after,
                        const std::string& what) {
  EXPECT_EQ(pddl_tokens(before, true), pddl_tokens(after, true)) << what;
}

TEST(SyntaxFormat, KitchenIsInTheCanonicalLayout) {
  const auto text = read_text(source_dir() / "domains" / "kitchen.pddl");
  ASSERT_TRUE(text);
  EXPECT_EQ(format_pddl(*text), *text);
}

TEST(SyntaxFormat, LaysOutSectionsAndActionsAsKitchen) {
  const std::string in =
      "(define (domain d) (:requirements :strips :typing) (:types a b - object c - a)\n"
      "(:predicates (p ?x - a) (q ?x - a ?y - b))\n"
      "; the only action\n"
      "(:action act :parameters (?x - a ?y - b) :precondition (and (p ?x)\n"
      "   (q ?x ?y)) :effect (not (p ?x))))";
  const std::string want =
      "(define (domain d)\n"
      "  (:requirements :strips :typing)\n"
      "\n"
      "  (:types a b - object\n"
      "          c - a)\n"
      "\n"
      "  (:predicates (p ?x - a)\n"
      "               (q ?x - a ?y - b))\n"
      "\n"
      "  ; the only action\n"
      "  (:action act\n"
      "    :parameters (?x - a ?y - b)\n"
      "    :precondition (and (p ?x) (q ?x ?y))\n"
      "    :effect (not (p ?x))))\n";
  EXPECT_EQ(format_pddl(in), want);
  EXPECT_EQ(format_pddl(want), want);
}

TEST(SyntaxFormat, CommentsStayWhereTheyStand) {
  const std::string in =
      "; header\n"
      "(define (problem p) ; trailing after the head\n"
      "  (:domain d)\n"
      "  (:init (a) ; first fact\n"
      "   ; between\n"
      "   (b))\n"
      "  (:goal (and (a) ; inside a formula\n"
      "   (b))))\n";
  const std::string out = format_pddl(in);
  expect_same_tokens(in, out, out);
  EXPECT_EQ(format_pddl(out), out);
  EXPECT_NE(out.find("(a)  ; first fact"), std::string::npos) << out;
  EXPECT_NE(out.find("\n         ; between\n"), std::string::npos) << out;
}

TEST(SyntaxFormat, LongFormulasBreakAfterTheirHead) {
  std::string in = "(define (domain d) (:action a :parameters () :precondition (and";
  for (int k = 0; k < 20; ++k) in += " (predicate-number-" + std::to_string(k) + ")";
  in += ") :effect (and)))";
  const std::string out = format_pddl(in);
  expect_same_tokens(in, out, out);
  EXPECT_EQ(format_pddl(out), out);
  std::size_t longest = 0, begin = 0;
  for (std::size_t nl; (nl = out.find('\n', begin)) != std::string::npos; begin = nl + 1)
    longest = std::max(longest, nl - begin);
  EXPECT_LE(longest, 100u) << out;
  EXPECT_NE(out.find("    :precondition (and (predicate-number-0)\n                       "
                     "(predicate-number-1)"),
            std::string::npos)
      << out;
}

TEST(SyntaxFormat, IpcCorpusKeepsItsMeaningAndIsIdempotent) {
  const auto corpus = ipc_corpus();
  if (!corpus) GTEST_SKIP() << "MDESC_SHARED_DIR not set";
  int files = 0, changed = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(*corpus)) {
    if (!entry.is_regular_file() || entry.path().extension() != ".pddl") continue;
    const auto text = read_text(entry.path());
    ASSERT_TRUE(text) << entry.path();
    ++files;
    const std::string once = format_pddl(*text);
    changed += once != *text;
    expect_same_tokens(*text, once, entry.path().string());
    EXPECT_EQ(format_pddl(once), once) << entry.path() << ": not idempotent";
    // The parser agrees: the formatted file reads with exactly the diagnostics the original had.
    source::SourceManager sm;
    diag::DiagnosticEngine a, b;
    (void)syntax::parse_file(sm, sm.add_buffer("before", *text), a);
    (void)syntax::parse_file(sm, sm.add_buffer("after", once), b);
    EXPECT_EQ(a.error_count(), b.error_count()) << entry.path();
    EXPECT_EQ(a.warning_count(), b.warning_count()) << entry.path();
  }
  EXPECT_GT(files, 100);
  std::cout << "[fmt] " << files << " corpus files, " << changed << " laid out differently\n";
}

}  // namespace
}  // namespace mdesc::testing
