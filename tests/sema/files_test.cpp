// The bundled domains and the IPC corpus, parsed and checked as `mdesc lint` does.
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "lint_support.hpp"
#include "support/paths.hpp"

namespace mdesc::sema {
namespace {

using diag::DiagId;
using diag::Severity;

TEST(SemaFiles, KitchenDomainIsClean) {
  auto l = testing::lint_files({(testing::source_dir() / "domains/kitchen.pddl").string()}, true);
  ASSERT_TRUE(l->domain.domain) << "domains/kitchen.pddl did not parse";
  EXPECT_EQ(l->dump(), "");
  EXPECT_EQ(l->domain.domain->actions.size(), 4u);
}

// Every construct of the paper's dialect (docs/language.md) on the verbatim listings,
// each diagnosed exactly once, with the fix-it that repairs it.
TEST(SemaFiles, PaperListingsShowEveryDialectDiagnostic) {
  auto l =
      testing::lint_files({(testing::source_dir() / "domains/paper-listings.pddl").string()}, true);
  ASSERT_TRUE(l->domain.domain);
  std::map<DiagId, std::size_t> counts;
  for (const auto& d : l->diags.diagnostics()) ++counts[d.id];
  const std::map<DiagId, std::size_t> expected = {
      {DiagId::PrefixNot, 4},                  // not(bound ...) x2, not (on ...), not (free ...)
      {DiagId::BareList, 5},                   // :effect ((...)) x2, :motion ((...)) x3
      {DiagId::NestedTerm, 3},                 // (free (manip)), (on (?s ?t)), (free (?m))
      {DiagId::UndeclaredVariable, 1},         // ?_m
      {DiagId::VariableAsAttribute, 1},        // ?frame
      {DiagId::MissingDescriptorArgument, 1},  // (direction-of ?s)
      {DiagId::DuplicateAction, 2},            // place (Listings 1, 3) and pour (3, 5)
      {DiagId::ActionWithoutEffect, 1},        // stir
  };
  EXPECT_EQ(counts, expected) << l->dump();

  const std::string text(l->sm.text(l->domain.domain->file));
  const auto* frame = l->find(DiagId::VariableAsAttribute);
  ASSERT_NE(frame, nullptr);
  EXPECT_EQ(frame->message, "'?frame' is not a parameter of action 'stir'");
  EXPECT_EQ(frame->notes[0].message,
            "parameters of 'stir' are ?l ?p ?m; rotate-around takes an object and one of its "
            "attributes");
  ASSERT_EQ(frame->fixits.size(), 1u);
  EXPECT_EQ(l->text(frame->fixits[0].range), "?frame");
  EXPECT_EQ(frame->fixits[0].replacement, "frame");

  const auto* wildcard = l->find(DiagId::UndeclaredVariable);
  ASSERT_NE(wildcard, nullptr);
  EXPECT_EQ(wildcard->message, "'?_m' is not a parameter of action 'pick'");
  EXPECT_EQ(wildcard->notes[0].message, "parameters of 'pick' are ?s ?t ?m");

  // (free (manip)) in Listing 1 names the parameter ?m, a (manipulator ?m): the fix-it writes
  // it, not the undeclared constant 'manip'.
  std::size_t manip = 0;
  for (const auto& d : l->diags.diagnostics()) {
    if (d.id != DiagId::NestedTerm || l->text(d.range) != "(manip)") continue;
    ++manip;
    ASSERT_EQ(d.fixits.size(), 1u) << d.message;
    EXPECT_EQ(d.fixits[0].replacement, "?m");
    EXPECT_NE(d.message.find("write '?m'"), std::string::npos) << d.message;
  }
  EXPECT_EQ(manip, 1u);

  const auto* missing = l->find(DiagId::MissingDescriptorArgument);
  ASSERT_NE(missing, nullptr);
  ASSERT_EQ(missing->fixits.size(), 1u);
  EXPECT_EQ(missing->fixits[0].replacement, " axis");
  EXPECT_EQ(text.substr(missing->fixits[0].range.begin - 2, 3), "?s)");
}

// Zero false errors on every (domain, problem) pair of the corpus; tyreworld names the tools
// `wrench`, `jack` and `pump` in its actions without declaring them as constants, which Fast
// Downward rejects too (exit 31 in the reference): those are the only errors.
TEST(SemaFiles, IpcCorpusHasNoFalseErrors) {
  auto corpus = testing::ipc_corpus();
  if (!corpus) GTEST_SKIP() << "MDESC_SHARED_DIR is not set or has no corpus/ipc";
  std::ifstream tsv(*corpus / "fd-translator-reference.tsv");
  ASSERT_TRUE(tsv) << "no fd-translator-reference.tsv in " << corpus->string();
  std::string line;
  std::getline(tsv, line);  // header: domain problem exit ...
  std::size_t pairs = 0;
  std::set<std::string> tyreworld_undeclared;
  while (std::getline(tsv, line)) {
    std::istringstream row(line);
    std::string domain, problem, fd_exit;
    if (!std::getline(row, domain, '\t') || !std::getline(row, problem, '\t')) continue;
    std::getline(row, fd_exit, '\t');
    ++pairs;
    auto l = testing::lint_files({(*corpus / domain).string(), (*corpus / problem).string()}, true);
    ASSERT_TRUE(l->domain.domain) << domain;
    ASSERT_EQ(l->problems.size(), 1u);
    ASSERT_TRUE(l->problems[0].problem) << problem;
    EXPECT_EQ(l->parse_errors, 0u) << domain << " " << problem << "\n" << l->dump();
    const bool tyreworld = domain.rfind("tyreworld/", 0) == 0;
    for (const auto& d : l->diags.diagnostics()) {
      if (d.severity != Severity::kError) continue;
      if (tyreworld && d.id == DiagId::UndeclaredObject && d.range.file == l->domain.domain->file) {
        tyreworld_undeclared.insert(l->text(d.range));
        continue;
      }
      ADD_FAILURE() << domain << " + " << problem << ": false error\n" << l->dump();
      break;
    }
    // Fast Downward rejects exactly the pairs where we report an error.
    EXPECT_EQ(fd_exit != "0", l->diags.has_errors()) << domain << " " << problem;
  }
  EXPECT_GE(pairs, 90u);
  EXPECT_EQ(tyreworld_undeclared, (std::set<std::string>{"jack", "pump", "wrench"}));
}

}  // namespace
}  // namespace mdesc::sema
