#include "mdesc/syntax/parser.hpp"

#include <gtest/gtest.h>

#include <sstream>

#include "mdesc/syntax/sexpr.hpp"
#include "support/files.hpp"
#include "support/paths.hpp"

namespace mdesc::syntax {
namespace {

using diag::DiagId;

struct Parsed {
  source::SourceManager sm;
  diag::DiagnosticEngine diags;
  ParsedFile file;
  source::FileId id = 0;
};

std::unique_ptr<Parsed> parse(std::string text) {
  auto p = std::make_unique<Parsed>();
  p->id = p->sm.add_buffer("t.pddl", std::move(text));
  p->file = parse_file(p->sm, p->id, p->diags);
  return p;
}

std::vector<DiagId> ids(const Parsed& p) {
  std::vector<DiagId> out;
  for (const auto& d : p.diags.diagnostics()) out.push_back(d.id);
  return out;
}

std::string dump(const Parsed& p) {
  std::ostringstream os;
  for (const auto& d : p.diags.diagnostics()) {
    auto lc = p.sm.line_col(d.range.start());
    os << lc.line << ":" << lc.column << " " << diag::code_string(d.id) << " " << d.message << "\n";
  }
  return os.str();
}

const char* kKitchen = R"((define (domain kitchen)
  (:requirements :strips :typing :negative-preconditions :motion-descriptors)
  (:types graspable surface manipulator liquid - object
          sponge bottle cup - graspable  table - surface)
  (:predicates (free ?m - manipulator) (bound ?o - graspable ?m - manipulator)
               (on ?o - graspable ?s - surface))
  (:attributes (axis ?o - graspable) - line
               (roi ?s - surface) - plane
               (pouring-frame ?c - cup) - frame (top ?c - cup) - point)
  (:action pick
    :parameters (?o - graspable ?s - surface ?m - manipulator)
    :precondition (and (free ?m) (on ?o ?s))
    :effect (and (bound ?o ?m) (not (on ?o ?s)) (not (free ?m)))
    :motion (and (perpendicular-to ?o axis) (* 2 (direction-of ?o axis)))))
)";

TEST(Parser, ParsesTheMotionExtension) {
  auto p = parse(kKitchen);
  ASSERT_TRUE(p->file.domain) << dump(*p);
  EXPECT_EQ(dump(*p), "");
  const Domain& d = *p->file.domain;
  EXPECT_EQ(d.name.key(), "kitchen");
  EXPECT_EQ(d.requirements.size(), 4u);
  ASSERT_EQ(d.types.size(), 8u);
  EXPECT_EQ(d.types[4].name.text(), "sponge");
  ASSERT_EQ(d.types[4].types.size(), 1u);
  EXPECT_EQ(d.types[4].types[0].key(), "graspable");
  ASSERT_EQ(d.attributes.size(), 4u);
  EXPECT_EQ(d.attributes[0].kind.key(), "line");
  EXPECT_EQ(d.attributes[2].kind.key(), "frame");
  EXPECT_EQ(d.attributes[3].kind.key(), "point");
  ASSERT_EQ(d.actions.size(), 1u);
  const Action& a = d.actions[0];
  EXPECT_EQ(a.params.size(), 3u);
  ASSERT_TRUE(a.precondition);
  EXPECT_EQ(a.precondition->kind, FormulaKind::kAnd);
  EXPECT_EQ(a.effect->children.size(), 3u);
  EXPECT_EQ(a.effect->children[1]->kind, FormulaKind::kNot);
  ASSERT_TRUE(a.motion);
  ASSERT_EQ(a.motion->calls.size(), 2u);
  EXPECT_EQ(a.motion->calls[0].descriptor.key(), "perpendicular-to");
  EXPECT_FALSE(a.motion->calls[0].has_weight);
  EXPECT_DOUBLE_EQ(a.motion->calls[1].weight, 2.0);
  ASSERT_EQ(a.motion->calls[1].args.size(), 2u);
  EXPECT_EQ(a.motion->calls[1].args[0].kind, MotionArg::Kind::kVariable);
  EXPECT_EQ(p->sm.text(a.motion->calls[1].args[1].range), "axis");
}

TEST(Parser, RangesAreExact) {
  auto p = parse(kKitchen);
  const Action& a = p->file.domain->actions[0];
  EXPECT_EQ(p->sm.text(a.name_range), "pick");
  EXPECT_EQ(p->sm.text(a.precondition->children[1]->range), "(on ?o ?s)");
  auto lc = p->sm.line_col(a.precondition->children[1]->range.start());
  EXPECT_EQ(lc.line, 12u);
  EXPECT_EQ(lc.column, 34u);
}

TEST(Parser, UnclosedParenPointsAtOpenerAndEnd) {
  auto p = parse("(define (domain d)\n  (:predicates (p ?x)\n");
  ASSERT_EQ(ids(*p).size(), 1u) << dump(*p);
  const auto& d = p->diags.diagnostics()[0];
  EXPECT_EQ(d.id, DiagId::UnbalancedOpen);
  EXPECT_EQ(p->sm.line_col(d.range.start()).line, 2u);
  ASSERT_EQ(d.labels.size(), 1u);
  EXPECT_EQ(d.labels[0].range.begin, p->sm.text(p->id).size());
}

TEST(Parser, ExtraCloseIsReportedAndSkipped) {
  auto p = parse("(define (domain d) (:predicates (p)))\n)");
  EXPECT_EQ(ids(*p), std::vector<DiagId>{DiagId::UnbalancedClose});
  EXPECT_TRUE(p->file.domain);
}

TEST(Parser, UnknownSectionAndRequirementSuggest) {
  auto p = parse("(define (domain d) (:requirements :typng :strips) (:predicate (p)))");
  ASSERT_EQ(ids(*p).size(), 2u) << dump(*p);
  EXPECT_NE(dump(*p).find("did you mean ':typing'"), std::string::npos);
  EXPECT_NE(dump(*p).find("did you mean ':predicates'"), std::string::npos);
  EXPECT_EQ(p->diags.diagnostics()[0].fixits.at(0).replacement, ":typing");
}

TEST(Parser, DuplicateSectionHasLabelAtFirst) {
  auto p = parse("(define (domain d) (:predicates (p)) (:predicates (q)))");
  ASSERT_EQ(ids(*p), std::vector<DiagId>{DiagId::DuplicateSection});
  EXPECT_EQ(p->diags.diagnostics()[0].labels.size(), 1u);
}

TEST(Parser, PaperDialectIsDiagnosedAndRepaired) {
  auto p = parse(R"((define (domain d)
 (:action place :parameters (?s ?t ?m)
  :precondition (and (sponge ?s) not(bound ?s ?m) (manipulator ?m))
  :effect ((on ?s ?t) (free (manip)) not (on (?s ?t)))
  :motion ((perpendicular-to ?t roi) (direction-of ?t roi))))
)");
  ASSERT_TRUE(p->file.domain);
  EXPECT_EQ(ids(*p), (std::vector<DiagId>{DiagId::PrefixNot, DiagId::BareList, DiagId::NestedTerm,
                                          DiagId::PrefixNot, DiagId::NestedTerm, DiagId::BareList}))
      << dump(*p);
  const Action& a = p->file.domain->actions[0];
  EXPECT_EQ(a.precondition->children[1]->kind, FormulaKind::kNot);
  EXPECT_EQ(a.effect->kind, FormulaKind::kAnd);
  EXPECT_EQ(a.effect->children.size(), 3u);
  EXPECT_EQ(a.motion->calls.size(), 2u);
  // The nested term fix-it unwraps the list; 'manip', no constant, is the manipulator ?m.
  EXPECT_EQ(p->diags.diagnostics()[2].fixits.at(0).replacement, "?m");
  EXPECT_EQ(p->diags.diagnostics()[4].fixits.at(0).replacement, "?s ?t");
  // Without a parameter it can name, unwrapping would write an undeclared constant: no fix-it.
  auto q = parse(R"((define (domain d)
 (:action place :parameters (?s ?m) :precondition (sponge ?s) :effect (free (manip))))
)");
  ASSERT_EQ(ids(*q), std::vector<DiagId>{DiagId::NestedTerm}) << dump(*q);
  EXPECT_TRUE(q->diags.diagnostics()[0].fixits.empty());
}

TEST(Parser, DeepNestingDoesNotOverflow) {
  std::string deep = "(define (domain d) (:action a :parameters () :precondition ";
  std::string opens, closes;
  for (int i = 0; i < 200000; ++i) opens += "(and ";
  deep += opens + std::string(200000, ')') + "))";
  auto p = parse(deep);
  EXPECT_EQ(ids(*p), std::vector<DiagId>{DiagId::NestingTooDeep}) << dump(*p);
  // Bare parentheses nested deep: one diagnostic, not one per level.
  std::string parens = "(define (domain d) (:action a :parameters () :precondition ";
  parens += std::string(200000, '(') + std::string(200000, ')') + "))";
  EXPECT_EQ(ids(*parse(parens)), std::vector<DiagId>{DiagId::UnexpectedToken});
  // Unterminated deep input too.
  auto q = parse(std::string(200000, '('));
  EXPECT_EQ(ids(*q), std::vector<DiagId>{DiagId::UnbalancedOpen});
}

TEST(Parser, GarbageAndEmptyInput) {
  EXPECT_EQ(ids(*parse("")), std::vector<DiagId>{DiagId::EmptyInput});
  EXPECT_EQ(ids(*parse("  ; only a comment\n")), std::vector<DiagId>{DiagId::EmptyInput});
  std::string bin;
  for (int i = 0; i < 4096; ++i) bin += static_cast<char>((i * 7919) & 0xFF);
  auto p = parse(bin);
  EXPECT_LE(p->diags.diagnostics().size(), 8u) << dump(*p);
  EXPECT_TRUE(p->diags.has_errors());
  auto nul = parse(std::string("(define (domain d)\0)", 20));
  EXPECT_EQ(ids(*nul), std::vector<DiagId>{DiagId::InvalidCharacter});
}

TEST(Parser, CrlfIsFine) {
  auto p = parse("(define (domain d)\r\n  (:predicates (p ?x))\r\n)\r\n");
  EXPECT_EQ(dump(*p), "");
}

TEST(Parser, ProblemFiles) {
  auto p = parse(R"((define (problem p1) (:domain kitchen)
  (:objects a b - sponge t - table)
  (:init (on a t) (= (total-cost) 0))
  (:goal (and (on b t))) (:metric minimize (total-cost))))");
  ASSERT_TRUE(p->file.problem) << dump(*p);
  EXPECT_EQ(dump(*p), "");
  const Problem& pr = *p->file.problem;
  EXPECT_EQ(pr.domain_name.key(), "kitchen");
  EXPECT_EQ(pr.objects.size(), 3u);
  EXPECT_EQ(pr.init.size(), 2u);
  EXPECT_EQ(pr.init[1].fact->kind, FormulaKind::kCompare);
  ASSERT_TRUE(pr.goal);
  EXPECT_TRUE(pr.metric.has_value());
}

TEST(ParserCorpus, EveryIpcFileParsesWithoutSyntaxErrors) {
  auto corpus = testing::ipc_corpus();
  if (!corpus) GTEST_SKIP() << "MDESC_SHARED_DIR not set: IPC corpus not available";
  std::size_t files = 0;
  for (const auto& path : testing::pddl_files(*corpus)) {
    auto p = parse(testing::read_text(path).value_or(""));
    ++files;
    EXPECT_EQ(dump(*p), "") << path;
    EXPECT_TRUE(p->file.domain || p->file.problem) << path;
  }
  EXPECT_GT(files, 50u);
}

}  // namespace
}  // namespace mdesc::syntax
