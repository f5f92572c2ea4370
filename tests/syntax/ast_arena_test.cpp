// Names are views: into the parsed file's text (kept alive by the Domain or Problem) or into
// the AstArena's chunks. These tests pin what that representation promises.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "mdesc/sema/check.hpp"
#include "mdesc/syntax/parser.hpp"
#include "mdesc/syntax/sexpr.hpp"

namespace mdesc::syntax {
namespace {

bool inside(std::string_view part, std::string_view whole) {
  return part.data() >= whole.data() && part.data() + part.size() <= whole.data() + whole.size();
}

TEST(AstArena, CopiesTheSpellingAndFoldsOnlyWhenNeeded) {
  AstArena store;
  std::string spelled = "Pick-Up";
  const Name mixed = store.make(spelled, {});
  spelled.assign("xxxxxxx");  // the name owns its bytes, not the caller's buffer
  EXPECT_EQ(mixed.text(), "Pick-Up");
  EXPECT_EQ(mixed.key(), "pick-up");
  const Name lower = store.make("place", {});
  EXPECT_EQ(lower.key(), "place");
  EXPECT_EQ(lower.key().data(), lower.text().data())
      << "an all-lower-case name needs no second copy";
  EXPECT_EQ(store.bytes_used(), 2 * 7u + 5u) << "a folded key and its spelling, then one copy";
  EXPECT_EQ(store.make("", {}).key(), "");
}

TEST(AstArena, ViewsSurviveGrowthAndMoves) {
  AstArena store;
  std::vector<Name> names;
  // Enough to need many chunks, including one name larger than any chunk.
  for (int i = 0; i < 50000; ++i) names.push_back(store.make("Name-" + std::to_string(i), {}));
  const std::string huge(3 * 1024 * 1024, 'Q');
  names.push_back(store.make(huge, {}));
  AstArena moved = std::move(store);
  for (int i = 0; i < 50000; ++i) {
    ASSERT_EQ(names[i].text(), "Name-" + std::to_string(i));
    ASSERT_EQ(names[i].key(), "name-" + std::to_string(i));
  }
  EXPECT_EQ(names.back().key(), std::string(huge.size(), 'q'));
  EXPECT_EQ(moved.make("After", {}).key(), "after");
}

TEST(AstArena, SourceNamesPointIntoTheKeptText) {
  auto text = std::make_shared<const std::string>("(On ?x)");
  AstArena store;
  store.keep_source(text);
  const Name x = store.make_in_source(std::string_view(*text).substr(4, 2), {});
  EXPECT_TRUE(inside(x.text(), *text)) << "a lower-case spelling is not copied";
  EXPECT_EQ(x.key().data(), x.text().data()) << "and is its own key";
  const Name on = store.make_in_source(std::string_view(*text).substr(1, 2), {});
  EXPECT_EQ(on.text(), "On");
  EXPECT_EQ(on.key(), "on");
  EXPECT_FALSE(inside(on.text(), *text)) << "one with upper case is copied next to its key";
  EXPECT_EQ(on.key().data() + on.key().size(), on.text().data());
  EXPECT_EQ(store.bytes_used(), 4u);
  text.reset();  // the store keeps the text alive
  EXPECT_EQ(x.text(), "?x");
  EXPECT_EQ(on.text(), "On");
}

TEST(AstArena, ANameIsOnePointerALengthAndARange) {
  // A 3 MB domain holds about 400k names: their size is most of the AST's memory.
  EXPECT_EQ(sizeof(Name), sizeof(const char*) + 4 + sizeof(source::SourceRange));
  const Name literal("over all", {7, 1, 9});
  EXPECT_EQ(literal.text(), "over all");
  EXPECT_EQ(literal.key(), "over all");
  EXPECT_EQ(literal.range.begin, 1u);
  EXPECT_FALSE(literal.is_variable());
  EXPECT_TRUE(Name("?o", {}).is_variable());
  EXPECT_EQ(Name().text(), "");
  EXPECT_EQ(Name().key(), "");
}

TEST(AstArena, NodeArraysAreAlignedCopiesThatSurviveGrowthAndMoves) {
  AstArena arena;
  std::vector<Seq<Term>> lists;
  for (int i = 0; i < 20000; ++i) {
    arena.copy("x");  // an odd byte between arrays: the next array must still be aligned
    std::vector<Term> terms(static_cast<std::size_t>(i % 5));
    for (std::size_t k = 0; k < terms.size(); ++k)
      terms[k].number = i * 10.0 + static_cast<double>(k);
    lists.push_back(arena.copy_of(std::span<const Term>(terms)));
    terms.assign(terms.size(), Term{});  // the arena holds a copy, not a view of `terms`
  }
  Formula* f = arena.create<Formula>();
  EXPECT_EQ(f->kind, FormulaKind::kAtom) << "created nodes are value-initialised";
  EXPECT_TRUE(f->children.empty());
  AstArena moved = std::move(arena);
  for (int i = 0; i < 20000; ++i) {
    ASSERT_EQ(lists[i].size(), static_cast<std::size_t>(i % 5));
    if (lists[i].empty()) continue;
    ASSERT_EQ(reinterpret_cast<std::uintptr_t>(lists[i].data()) % alignof(Term), 0u);
    for (std::size_t k = 0; k < lists[i].size(); ++k)
      ASSERT_EQ(lists[i][k].number, i * 10.0 + static_cast<double>(k));
  }
  EXPECT_TRUE(moved.copy_of(std::span<const Term>()).empty());
  EXPECT_EQ(moved.new_array<Term>(0), nullptr);
}

TEST(AstArena, ParsedNamesOutliveTheSourceManager) {
  std::unique_ptr<Domain> domain;
  {
    source::SourceManager sm;
    diag::DiagnosticEngine diags;
    const auto file = sm.add_buffer("t.pddl", "(define (domain D) (:predicates (Free ?M)))");
    domain = parse_file(sm, file, diags).domain;
    ASSERT_TRUE(domain);
    EXPECT_FALSE(diags.has_errors());
  }
  ASSERT_EQ(domain->predicates.size(), 1u);
  EXPECT_EQ(domain->name.text(), "D");
  EXPECT_EQ(domain->predicates[0].name.text(), "Free");
  EXPECT_EQ(domain->predicates[0].name.key(), "free");
  EXPECT_EQ(domain->predicates[0].params[0].name.key(), "?m");
}

TEST(AstArena, CaseInsensitiveAcrossTheRepresentation) {
  // Declared in one case, used in others: keys agree, spellings stay as written, and sema
  // resolves every use (no undeclared predicate, type or parameter).
  source::SourceManager sm;
  diag::DiagnosticEngine diags;
  const auto file = sm.add_buffer("t.pddl", R"((define (domain Mixed)
  (:requirements :STRIPS :Typing)
  (:types Block)
  (:predicates (ON ?X - block ?Y - BLOCK) (clear ?b - Block))
  (:action Move :parameters (?A - block ?B - block)
    :precondition (and (Clear ?a) (on ?A ?b))
    :effect (and (NOT (On ?a ?B)) (CLEAR ?B))))
)");
  ParsedFile parsed = parse_file(sm, file, diags);
  ASSERT_TRUE(parsed.domain);
  sema::check_domain(sm, *parsed.domain, diags);
  EXPECT_FALSE(diags.has_errors());
  for (const auto& d : diags.diagnostics()) ADD_FAILURE() << d.message;
  const Domain& dom = *parsed.domain;
  EXPECT_EQ(dom.requirements[0].text(), ":STRIPS");
  EXPECT_EQ(dom.requirements[0].key(), ":strips");
  EXPECT_EQ(dom.predicates[0].name.text(), "ON");
  EXPECT_EQ(dom.predicates[0].name.key(), "on");
  const Formula& pre = *dom.actions[0].precondition;
  EXPECT_EQ(pre.children[0]->head.text(), "Clear");
  EXPECT_EQ(pre.children[0]->head.key(), "clear");
  EXPECT_EQ(pre.children[1]->args[0].name.key(), "?a");
}

TEST(SExpr, ChildrenAreContiguousAndUnclosedListsEndAtTheInput) {
  source::SourceManager sm;
  diag::DiagnosticEngine diags;
  const auto file = sm.add_buffer("t.pddl", "(a (b c) (d (e)) f) (g (h");
  const SExprFile sx = read_sexprs(sm, file, diags);
  ASSERT_EQ(sx.roots.size(), 2u);
  auto texts = [&](const SNode& n) {
    std::vector<std::string> out;
    for (auto c : sx.children(n)) out.emplace_back(sx.text_of(sx.node(c)));
    return out;
  };
  const SNode& first = sx.node(sx.roots[0]);
  EXPECT_EQ(texts(first), (std::vector<std::string>{"a", "(b c)", "(d (e))", "f"}));
  EXPECT_EQ(texts(sx.node(sx.children(first)[2])), (std::vector<std::string>{"d", "(e)"}));
  const SNode& second = sx.node(sx.roots[1]);
  EXPECT_FALSE(second.closed);
  EXPECT_EQ(texts(second), (std::vector<std::string>{"g", "(h"}));
  EXPECT_EQ(second.end, sx.text.size());
  EXPECT_EQ(sx.max_depth, 3u);
  ASSERT_EQ(diags.diagnostics().size(), 1u);
  EXPECT_EQ(diags.diagnostics()[0].id, diag::DiagId::UnbalancedOpen);
}

}  // namespace
}  // namespace mdesc::syntax
