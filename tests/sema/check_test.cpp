// The checks of docs/lint.md, one or more tests per check: the diagnostic kind, where
// it points, what it says, and that one root cause gives one diagnostic.
#include <gtest/gtest.h>

#include "lint_support.hpp"

namespace mdesc::sema {
namespace {

using diag::DiagId;
using diag::Severity;
using testing::lint;

// A small kitchen: every test adds what it needs to the declarations and after them.
struct Extra {
  std::string predicates;  ///< appended inside (:predicates ...)
  std::string attributes;  ///< appended inside (:attributes ...)
  std::string sections;    ///< whole sections after the declarations
  std::string requirements = ":strips :typing :negative-preconditions :motion-descriptors";
  Extra& preds(std::string s) { return predicates = std::move(s), *this; }
  Extra& attrs(std::string s) { return attributes = std::move(s), *this; }
  Extra& secs(std::string s) { return sections = std::move(s), *this; }
  Extra& reqs(std::string s) { return requirements = std::move(s), *this; }
};

std::string kitchen(const std::string& actions, const Extra& extra = {}) {
  return "(define (domain k)\n"
         "  (:requirements " +
         extra.requirements +
         ")\n"
         "  (:types graspable surface manipulator - object\n"
         "          sponge cup - graspable table - surface)\n"
         "  (:predicates (free ?m - manipulator) (bound ?o - graspable ?m - manipulator)\n"
         "               (on ?o - graspable ?s - surface) " +
         extra.predicates +
         ")\n"
         "  (:attributes (axis ?o - graspable) - line (roi ?s - surface) - plane\n"
         "               (top ?c - cup) - point (pouring-frame ?c - cup) - frame " +
         extra.attributes + ")\n" + extra.sections + actions + ")\n";
}

// An action that uses every kitchen predicate and attribute, so that tests see only the
// diagnostics they provoke.
const std::string kUseAll =
    "  (:action use-all :parameters (?o - cup ?s - table ?m - manipulator)\n"
    "    :precondition (and (free ?m) (on ?o ?s))\n"
    "    :effect (and (bound ?o ?m) (not (free ?m)))\n"
    "    :motion (and (direction-of ?o axis) (direction-of ?s roi) (reachable ?o top)\n"
    "                 (direction-of ?o pouring-frame)))\n";

TEST(SemaCheck, CleanKitchenHasNoDiagnostics) {
  auto l = lint(kitchen(kUseAll));
  EXPECT_EQ(l->dump(), "");
}

// ---- declarations ----------------------------------------------------------------------

// A typed domain with the given :types, :predicates and one action.
std::unique_ptr<testing::Linted> typed(const std::string& types, const std::string& predicates,
                                       const std::string& action) {
  return lint("(define (domain d) (:requirements :typing)\n (:types " + types +
              ")\n (:predicates " + predicates + ")\n " + action + ")");
}

TEST(SemaDeclarations, RepeatedTypeAddsParentsOrWarns) {
  // IPC storage declares `area - object` and later `area - surface`: multiple inheritance.
  auto l = typed("surface area - object area crate - surface hoist hoist", "(on ?x - surface)",
                 "(:action a :parameters (?x - area) :precondition (on ?x) :effect (not (on ?x)))");
  EXPECT_EQ(l->count(DiagId::TypeMismatch), 0u) << l->dump();
  ASSERT_EQ(l->count(DiagId::DuplicateType), 1u) << l->dump();
  const auto* d = l->find(DiagId::DuplicateType);
  EXPECT_EQ(d->severity, Severity::kWarning);
  EXPECT_NE(d->message.find("'hoist'"), std::string::npos);
}

TEST(SemaDeclarations, UnknownParentTypeSuggestsAndDoesNotCascade) {
  auto l = typed("graspable - object sponge cloth - graspbale", "(held ?g - graspable)",
                 "(:action a :parameters (?s - sponge) :precondition (held ?s) "
                 ":effect (not (held ?s)))");
  ASSERT_EQ(l->count(DiagId::UnknownParentType), 1u) << l->dump();  // one `graspbale` written
  const auto* d = l->find(DiagId::UnknownParentType);
  EXPECT_NE(d->message.find("did you mean 'graspable'"), std::string::npos);
  // A warning at most (planners take the parent as a type of its own), with the fix-it.
  EXPECT_EQ(d->severity, Severity::kWarning);
  ASSERT_EQ(d->fixits.size(), 1u);
  EXPECT_EQ(l->text(d->fixits[0].range), "graspbale");
  EXPECT_EQ(d->fixits[0].replacement, "graspable");
  EXPECT_EQ(l->count(DiagId::TypeMismatch), 0u) << l->dump();
}

TEST(SemaDeclarations, UndeclaredParentTypeIsImplicitlyDeclared) {
  // `vehicle` is only ever a parent: a type below object, usable like any other.
  auto l = typed("truck plane - vehicle place", "(at ?v - vehicle ?p - place)",
                 "(:action a :parameters (?v - vehicle ?t - truck ?p - place) "
                 ":precondition (at ?t ?p) :effect (and (at ?v ?p) (not (at ?t ?p))))");
  EXPECT_EQ(l->ids(), std::vector<DiagId>{DiagId::UnknownParentType}) << l->dump();
  EXPECT_EQ(l->find(DiagId::UnknownParentType)->severity, Severity::kWarning);
  EXPECT_TRUE(l->find(DiagId::UnknownParentType)->fixits.empty());
  EXPECT_FALSE(l->diags.has_errors());
  // And it is a real type: a place is not a vehicle.
  auto m = typed("truck - vehicle place", "(at ?v - vehicle ?p - place)",
                 "(:action a :parameters (?p - place) :precondition (at ?p ?p) "
                 ":effect (not (at ?p ?p)))");
  EXPECT_EQ(m->count(DiagId::TypeMismatch), 2u) << m->dump();  // precondition and effect
}

TEST(SemaDeclarations, TypeCycleReportedOnceAndTerminates) {
  auto l = typed("a - b b - c c - a self - self", "(p ?x - a)",
                 "(:action x :parameters (?y - b) :precondition (p ?y) :effect (not (p ?y)))");
  EXPECT_EQ(l->count(DiagId::TypeCycle), 2u) << l->dump();
  EXPECT_NE(l->dump().find("a - b - c - a"), std::string::npos) << l->dump();
  EXPECT_EQ(l->count(DiagId::TypeMismatch), 0u);
}

TEST(SemaDeclarations, DuplicatesPointAtTheFirstDeclaration) {
  auto l = lint(kitchen(kUseAll + kUseAll, Extra().secs("  (:constants c1 c1 - cup)\n"
                                                        "  (:functions (f) (f ?x))\n")));
  EXPECT_EQ(l->count(DiagId::DuplicateConstant), 1u) << l->dump();
  EXPECT_EQ(l->count(DiagId::DuplicateFunction), 1u);
  ASSERT_EQ(l->count(DiagId::DuplicateAction), 1u);
  const auto* d = l->find(DiagId::DuplicateAction);
  ASSERT_EQ(d->notes.size(), 1u);
  EXPECT_EQ(d->notes[0].message, "first declared here");
  EXPECT_LT(d->notes[0].range.begin, d->range.begin);
}

TEST(SemaDeclarations, DuplicatePredicateNotesItsArity) {
  auto l = lint(kitchen(kUseAll, Extra().preds("(free ?x ?y)")));
  ASSERT_EQ(l->count(DiagId::DuplicatePredicate), 1u) << l->dump();
  EXPECT_EQ(l->find(DiagId::DuplicatePredicate)->notes[0].message,
            "first declared here with 1 parameter");
}

TEST(SemaDeclarations, DuplicateParameters) {
  auto l = lint(kitchen(kUseAll + "  (:action b :parameters (?m - manipulator ?m - manipulator)\n"
                                  "    :precondition (free ?m) :effect (not (free ?m)))\n",
                        Extra().preds("(near ?x ?x)")));
  EXPECT_EQ(l->count(DiagId::DuplicateParameter), 1u) << l->dump();
  // In a predicate declaration the names only document: a warning (IPC logistics has one).
  ASSERT_EQ(l->count(DiagId::DuplicateParameterName), 1u);
  EXPECT_EQ(l->find(DiagId::DuplicateParameterName)->severity, Severity::kWarning);
}

TEST(SemaDeclarations, AttributeDeclarations) {
  auto l =
      lint(kitchen(kUseAll, Extra().attrs("(rim ?c - cup) - circle (grip ?a ?b) - frame "
                                          "(axis ?s - sponge) - line (roi ?c - cup) - plane")));
  ASSERT_EQ(l->count(DiagId::UnknownAttributeKind), 1u) << l->dump();
  EXPECT_NE(l->find(DiagId::UnknownAttributeKind)->message.find("'circle'"), std::string::npos);
  EXPECT_EQ(l->count(DiagId::MalformedAttribute), 1u);
  // axis is already declared for graspable, of which sponge is a subtype; roi is declared for
  // surface, which cup is not: a separate attribute of the same name.
  ASSERT_EQ(l->count(DiagId::DuplicateAttribute), 1u);
  EXPECT_NE(l->find(DiagId::DuplicateAttribute)->message.find("'axis'"), std::string::npos);
}

// ---- references ------------------------------------------------------------------------

TEST(SemaReferences, UndeclaredPredicateOncePerUseNoArity) {
  auto l = lint(kitchen(kUseAll + "  (:action b :parameters (?o - cup ?s - table)\n"
                                  "    :precondition (and (onn ?o ?s ?s) (clean ?s))\n"
                                  "    :effect (onn ?o ?s))\n"));
  EXPECT_EQ(l->count(DiagId::UndeclaredPredicate), 3u) << l->dump();
  EXPECT_EQ(l->count(DiagId::WrongArity), 0u);
  EXPECT_NE(l->find(DiagId::UndeclaredPredicate)->message.find("did you mean 'on'"),
            std::string::npos);
}

TEST(SemaReferences, TypeNamedPredicateExplainsTyping) {
  auto l = lint(kitchen(kUseAll +
                        "  (:action b :parameters (?m - manipulator ?s)\n"
                        "    :precondition (and (sponge ?s) (free ?m)) :effect (bound ?s ?m))\n"));
  const auto* d = l->find(DiagId::UndeclaredPredicate);
  ASSERT_NE(d, nullptr) << l->dump();
  ASSERT_FALSE(d->notes.empty());
  EXPECT_NE(d->notes[0].message.find("'?x - sponge'"), std::string::npos);
}

TEST(SemaReferences, UndeclaredConstant) {
  auto l = lint(kitchen(kUseAll + "  (:action b :parameters (?m - manipulator)\n"
                                  "    :precondition (and (free ?m) (on cup2 table1))\n"
                                  "    :effect (bound cup1 ?m))\n",
                        Extra().secs("  (:constants cup1 - cup table1 - table)\n")));
  ASSERT_EQ(l->count(DiagId::UndeclaredObject), 1u) << l->dump();
  EXPECT_NE(l->find(DiagId::UndeclaredObject)->message.find("'cup2'; did you mean 'cup1'"),
            std::string::npos);
}

TEST(SemaReferences, UndeclaredTypeDoesNotCascade) {
  auto l = lint(kitchen(kUseAll + "  (:action b :parameters (?a ?b - spnge ?m - manipulator)\n"
                                  "    :precondition (and (free ?m) (bound ?a ?m) (bound ?b ?m))\n"
                                  "    :effect (not (free ?m)))\n"));
  ASSERT_EQ(l->count(DiagId::UndeclaredType), 1u) << l->dump();  // one `spnge` written
  const auto* d = l->find(DiagId::UndeclaredType);
  EXPECT_NE(d->message.find("did you mean 'sponge'"), std::string::npos);
  ASSERT_EQ(d->fixits.size(), 1u);  // the typo gets the fix-it that writes the suggestion
  EXPECT_EQ(l->text(d->fixits[0].range), "spnge");
  EXPECT_EQ(d->fixits[0].replacement, "sponge");
  EXPECT_EQ(l->count(DiagId::TypeMismatch), 0u);
}

TEST(SemaReferences, UndeclaredVariableListsParameters) {
  auto l = lint(kitchen(kUseAll + "  (:action b :parameters (?o - cup ?m - manipulator)\n"
                                  "    :precondition (bound ?o ?mm) :effect (free ?m))\n"));
  const auto* d = l->find(DiagId::UndeclaredVariable);
  ASSERT_NE(d, nullptr) << l->dump();
  EXPECT_EQ(d->message, "'?mm' is not a parameter of action 'b'; did you mean '?m'?");
  ASSERT_FALSE(d->notes.empty());
  EXPECT_EQ(d->notes[0].message, "parameters of 'b' are ?o ?m");
  EXPECT_EQ(l->count(DiagId::TypeMismatch), 0u);
}

TEST(SemaReferences, WrongArityNotesTheDeclaration) {
  auto l = lint(kitchen(kUseAll + "  (:action b :parameters (?o - cup ?m - manipulator)\n"
                                  "    :precondition (bound ?o) :effect (free ?m ?m))\n"));
  ASSERT_EQ(l->count(DiagId::WrongArity), 2u) << l->dump();
  const auto* d = l->find(DiagId::WrongArity);
  EXPECT_EQ(d->message, "predicate 'bound' takes 2 arguments, but 1 is given");
  ASSERT_EQ(d->notes.size(), 1u);
  EXPECT_EQ(d->notes[0].message, "'bound' is declared here with 2 parameters");
  EXPECT_EQ(l->text(d->notes[0].range).rfind("(bound", 0), 0u);
}

TEST(SemaReferences, TypeMismatchRespectsHierarchyAndEither) {
  auto l = lint(kitchen(kUseAll +
                        "  (:action b :parameters (?o - cup ?t - table ?e - (either cup table)\n"
                        "                          ?g - object ?m - manipulator)\n"
                        "    :precondition (and (on ?o ?t) (on ?e ?t) (on ?g ?t) (on ?t ?o))\n"
                        "    :effect (bound ?o ?m))\n"));
  // cup <= graspable fits; (either cup table) may be a cup; object may be a graspable; only
  // (on ?t ?o) can never hold: a table is no graspable and a cup no surface.
  ASSERT_EQ(l->count(DiagId::TypeMismatch), 2u) << l->dump();
  const auto* d = l->find(DiagId::TypeMismatch);
  EXPECT_EQ(d->message, "argument 1 of 'on' must be a graspable, but '?t' is a table");
}

TEST(SemaReferences, MissingRequirementWarnsOnceWithFixit) {
  auto l = lint(kitchen(kUseAll +
                            "  (:action b :parameters (?o - cup ?m - manipulator)\n"
                            "    :precondition (and (not (free ?m)) (or (bound ?o ?m) (free ?m)))\n"
                            "    :effect (when (free ?m) (not (free ?m))))\n"
                            "  (:action c :parameters (?m - manipulator)\n"
                            "    :precondition (or (free ?m) (free ?m)) :effect (free ?m))\n",
                        Extra().reqs(":strips :typing :motion-descriptors")));
  EXPECT_EQ(l->count(DiagId::MissingRequirement), 3u) << l->dump();
  const auto* d = l->find(DiagId::MissingRequirement);
  EXPECT_EQ(d->severity, Severity::kWarning);
  EXPECT_NE(d->message.find("':negative-preconditions'"), std::string::npos);
  ASSERT_EQ(d->fixits.size(), 1u);
  EXPECT_EQ(d->fixits[0].replacement, " :negative-preconditions");
  EXPECT_EQ(d->fixits[0].range.begin, d->fixits[0].range.end);
  EXPECT_EQ(l->sm.text(l->domain.domain->file).at(d->fixits[0].range.begin), ')');
}

TEST(SemaReferences, ImpliedRequirementsAreHonoured) {
  auto l = lint(
      "(define (domain d) (:requirements :adl)\n"
      " (:types t) (:predicates (p ?x - t) (q))\n"
      " (:action a :parameters (?x - t)\n"
      "   :precondition (and (not (p ?x)) (exists (?y - t) (p ?y)) (forall (?y) (imply (p ?y) "
      "(q))))\n"
      "   :effect (forall (?y - t) (when (p ?y) (not (p ?y))))))");
  EXPECT_EQ(l->count(DiagId::MissingRequirement), 0u) << l->dump();
}

TEST(SemaReferences, NoRequirementsSectionGetsOneSectionFixit) {
  auto l = lint(
      "(define (domain d)\n"
      " (:types t) (:predicates (p ?x - t))\n"
      " (:action a :parameters (?x - t) :precondition (not (p ?x)) :effect (p ?x)))");
  ASSERT_EQ(l->count(DiagId::MissingRequirement), 2u) << l->dump();
  std::size_t fixits = 0;
  for (const auto& d : l->diags.diagnostics())
    for (const auto& f : d.fixits) {
      ++fixits;
      EXPECT_EQ(f.replacement, "\n  (:requirements :strips :typing :negative-preconditions)");
    }
  EXPECT_EQ(fixits, 1u);
}

TEST(SemaReferences, ConstructsOutOfPlace) {
  auto l = lint(
      "(define (domain d) (:requirements :adl :derived-predicates)\n"
      " (:predicates (p) (q) (r))\n"
      " (:derived (r) (p))\n"
      " (:action a :parameters () :precondition (when (p) (q))\n"
      "   :effect (and (or (p) (q)) (r))))");
  EXPECT_EQ(l->count(DiagId::NotAllowedHere), 2u) << l->dump();
  EXPECT_EQ(l->count(DiagId::DerivedInEffect), 1u);
}

TEST(SemaReferences, FunctionsAndCosts) {
  auto l = lint(
      "(define (domain d) (:requirements :typing :action-costs)\n"
      " (:types t) (:predicates (p ?x - t)) (:functions (total-cost) - number)\n"
      " (:action a :parameters (?x - t) :precondition (p ?x)\n"
      "   :effect (and (not (p ?x)) (increase (total-cost) 1) (increase (total-cots) 1))))");
  ASSERT_EQ(l->count(DiagId::UndeclaredFunction), 1u) << l->dump();
  EXPECT_NE(l->find(DiagId::UndeclaredFunction)->message.find("did you mean 'total-cost'"),
            std::string::npos);
  EXPECT_EQ(l->count(DiagId::MissingRequirement), 0u);
}

// ---- motion ----------------------------------------------------------------------------

std::unique_ptr<testing::Linted> motion(const std::string& params, const std::string& motion,
                                        const std::string& precondition = "(free ?m)") {
  return lint(kitchen(kUseAll + "  (:action b :parameters (" + params + " ?m - manipulator)\n" +
                      "    :precondition " + precondition + " :effect (not (free ?m))\n" +
                      "    :motion " + motion + ")\n"));
}

TEST(SemaMotion, UnknownDescriptorSuggests) {
  auto l = motion("?o - cup", "(rotate_around ?o axis)");
  ASSERT_EQ(l->ids(), std::vector<DiagId>{DiagId::UnknownDescriptor}) << l->dump();
  const auto* d = l->find(DiagId::UnknownDescriptor);
  EXPECT_NE(d->message.find("did you mean 'rotate-around'"), std::string::npos);
  ASSERT_EQ(d->fixits.size(), 1u);
  EXPECT_EQ(l->text(d->fixits[0].range), "rotate_around");
  EXPECT_EQ(d->fixits[0].replacement, "rotate-around");
  // No suggestion, no fix-it.
  auto far = motion("?o - cup", "(spin-wildly ?o axis)");
  ASSERT_EQ(far->ids(), std::vector<DiagId>{DiagId::UnknownDescriptor}) << far->dump();
  EXPECT_TRUE(far->find(DiagId::UnknownDescriptor)->fixits.empty());
}

TEST(SemaMotion, MissingAttributeWithUniqueFitGetsFixit) {
  // A sponge has one attribute (axis); parallel-to accepts a line.
  auto l = motion("?s - sponge", "(parallel-to ?s)");
  ASSERT_EQ(l->ids(), std::vector<DiagId>{DiagId::MissingDescriptorArgument}) << l->dump();
  const auto* d = l->find(DiagId::MissingDescriptorArgument);
  ASSERT_EQ(d->fixits.size(), 1u);
  EXPECT_EQ(d->fixits[0].replacement, " axis");
  // A cup has axis, top, pouring-frame: direction-of accepts all, so nothing is certain.
  auto l2 = motion("?c - cup", "(direction-of ?c)");
  const auto* d2 = l2->find(DiagId::MissingDescriptorArgument);
  ASSERT_NE(d2, nullptr) << l2->dump();
  EXPECT_TRUE(d2->fixits.empty());
  EXPECT_NE(l2->dump().find("missing its attribute"), std::string::npos);
  bool listed = false;
  for (const auto& n : d2->notes)
    listed = listed || n.message == "?c (cup) has axis (line), top (point), pouring-frame (frame)";
  EXPECT_TRUE(listed);
}

TEST(SemaMotion, ExtraAndNumberArguments) {
  auto l = motion("?o - cup",
                  "(and (direction-of ?o axis top) (angle-between ?o axis) "
                  "(angle-between ?o axis 270) (angle-between ?o axis 45))");
  EXPECT_EQ(l->count(DiagId::ExtraDescriptorArgument), 1u) << l->dump();
  EXPECT_EQ(l->count(DiagId::MissingDescriptorArgument), 1u);
  EXPECT_EQ(l->count(DiagId::BadNumberArgument), 1u);
  EXPECT_EQ(l->ids().size(), 3u);
}

TEST(SemaMotion, FirstArgumentMustBeAParameter) {
  auto l = motion("?o - cup", "(and (direction-of cup1 axis) (direction-of ?x axis))");
  EXPECT_EQ(l->count(DiagId::DescriptorObjectNotParameter), 1u) << l->dump();
  ASSERT_EQ(l->count(DiagId::UndeclaredVariable), 1u);
  EXPECT_EQ(l->find(DiagId::UndeclaredVariable)->message, "'?x' is not a parameter of action 'b'");
}

TEST(SemaMotion, VariableWhereAttributeBelongs) {
  auto l = motion("?c - cup", "(direction-of ?c ?pouring-frame)");
  const auto* d = l->find(DiagId::VariableAsAttribute);
  ASSERT_NE(d, nullptr) << l->dump();
  EXPECT_EQ(d->message, "'?pouring-frame' is not a parameter of action 'b'");
  EXPECT_EQ(d->notes[0].message,
            "parameters of 'b' are ?c ?m; direction-of takes an object and one of its attributes");
  ASSERT_EQ(d->fixits.size(), 1u);
  EXPECT_EQ(d->fixits[0].replacement, "pouring-frame");
  auto l2 = motion("?c - cup", "(direction-of ?c ?m)");
  ASSERT_EQ(l2->count(DiagId::VariableAsAttribute), 1u) << l2->dump();
  EXPECT_TRUE(l2->find(DiagId::VariableAsAttribute)->fixits.empty());
}

TEST(SemaMotion, AttributeMustBelongToTheTypeInherited) {
  // Cups inherit axis from graspable; roi belongs to surfaces.
  auto l = motion("?c - cup", "(and (direction-of ?c axis) (direction-of ?c roi))");
  ASSERT_EQ(l->ids(), std::vector<DiagId>{DiagId::AttributeNotForType}) << l->dump();
  const auto* d = l->find(DiagId::AttributeNotForType);
  EXPECT_EQ(d->message, "'roi' is not an attribute of ?c (cup)");
  EXPECT_EQ(d->notes[0].message, "?c (cup) has axis (line), top (point), pouring-frame (frame)");
}

TEST(SemaMotion, AttributeKindMustBeAccepted) {
  auto l = motion("?c - cup", "(parallel-to ?c top)");
  ASSERT_EQ(l->ids(), std::vector<DiagId>{DiagId::AttributeKindNotAccepted}) << l->dump();
  EXPECT_EQ(l->find(DiagId::AttributeKindNotAccepted)->notes[0].message,
            "'parallel-to' accepts a line, plane or frame");
}

TEST(SemaMotion, UnknownAttributeAndEmptyMotion) {
  auto l = motion("?c - cup", "(direction-of ?c axsi)");
  ASSERT_EQ(l->ids(), std::vector<DiagId>{DiagId::UnknownAttribute}) << l->dump();
  EXPECT_NE(l->find(DiagId::UnknownAttribute)->message.find("did you mean 'axis'"),
            std::string::npos);
  auto l2 = motion("?c - cup", "()");
  EXPECT_EQ(l2->count(DiagId::EmptyMotion), 1u) << l2->dump();
}

TEST(SemaMotion, UntypedParametersInferOrDefer) {
  // Paper style: (sponge ?s) in the precondition makes ?s a sponge.
  auto body = [&](const std::string& motion_text, const std::string& pre) {
    return lint(kitchen(kUseAll +
                            "  (:action b :parameters (?m - manipulator ?s)\n"
                            "    :precondition (and (free ?m) " +
                            pre +
                            ") :effect (not (free ?m))\n"
                            "    :motion " +
                            motion_text + ")\n",
                        Extra().preds("(sponge ?x) (table ?x)")));
  };
  auto inferred = body("(direction-of ?s roi)", "(sponge ?s)");
  EXPECT_EQ(inferred->count(DiagId::AttributeNotForType), 1u) << inferred->dump();
  auto fine = body("(direction-of ?s axis)", "(sponge ?s)");
  EXPECT_EQ(fine->count(DiagId::AttributeNotForType), 0u) << fine->dump();
  // Nothing says what ?s is: the attribute check waits for --world.
  auto deferred = body("(direction-of ?s roi)", "(table ?m)");
  EXPECT_EQ(deferred->count(DiagId::AttributeNotForType), 0u) << deferred->dump();
  // ... but a kind every declaration of the name has can still be checked.
  auto kind = body("(parallel-to ?s top)", "(table ?m)");
  EXPECT_EQ(kind->count(DiagId::AttributeKindNotAccepted), 1u) << kind->dump();
}

TEST(SemaMotion, GeometricPreconditionsAndWeights) {
  auto l = motion("?c - cup", "(and (* 0 (direction-of ?c axis)) (* 2 (direction-of ?c top)))",
                  "(and (free ?m) (reachable ?c top) (direction-of ?c axis))");
  EXPECT_EQ(l->count(DiagId::BadWeight), 1u) << l->dump();
  EXPECT_EQ(l->count(DiagId::DescriptorInPrecondition), 1u);
  EXPECT_EQ(l->count(DiagId::UndeclaredPredicate), 0u);
  EXPECT_EQ(l->ids().size(), 2u);
  auto bad = motion("?c - cup", "(reachable ?c top)", "(and (free ?m) (reachable ?c axis))");
  EXPECT_EQ(bad->count(DiagId::AttributeKindNotAccepted), 1u) << bad->dump();
}

TEST(SemaMotion, MotionWithoutRequirementWarnsWithFixit) {
  auto l = lint(kitchen(kUseAll, Extra().reqs(":strips :typing")));
  ASSERT_EQ(l->count(DiagId::MissingRequirement), 1u) << l->dump();
  const auto* d = l->find(DiagId::MissingRequirement);
  EXPECT_NE(d->message.find(":motion-descriptors"), std::string::npos);
  ASSERT_EQ(d->fixits.size(), 1u);
  EXPECT_EQ(d->fixits[0].replacement, " :motion-descriptors");
}

// ---- hygiene ---------------------------------------------------------------------------

TEST(SemaHygiene, Warnings) {
  auto l = lint(
      kitchen(kUseAll + "  (:action b :parameters (?o - cup ?s - table ?m - manipulator)\n"
                        "    :precondition (and (free ?m) (not (free ?m)))\n"
                        "    :effect (and (bound ?o ?m) (not (bound ?o ?m))))\n"
                        "  (:action c :parameters (?m - manipulator) :precondition (free ?m))\n",
              Extra().preds("(spare ?x)").attrs("(handle ?c - cup) - line")));
  EXPECT_EQ(l->count(DiagId::UnusedParameter), 1u) << l->dump();  // ?s of b
  EXPECT_EQ(l->count(DiagId::ContradictoryPrecondition), 1u);
  EXPECT_EQ(l->count(DiagId::AddDeleteSameAtom), 1u);
  EXPECT_EQ(l->count(DiagId::ActionWithoutEffect), 1u);
  EXPECT_EQ(l->count(DiagId::UnusedPredicate), 1u);
  EXPECT_EQ(l->count(DiagId::UnusedAttribute), 1u);
  EXPECT_EQ(l->diags.error_count(), 0u);
  for (const auto& d : l->diags.diagnostics()) EXPECT_EQ(d.severity, Severity::kWarning);

  auto quiet = lint(kitchen(kUseAll, Extra().preds("(spare ?x)")), "", CheckOptions{false});
  EXPECT_EQ(quiet->dump(), "");
}

// ---- problems --------------------------------------------------------------------------

TEST(SemaProblem, ObjectsFactsAndGoal) {
  auto l = lint(kitchen(kUseAll, Extra().secs("  (:constants jaco - manipulator)\n")),
                "(define (problem p) (:domain kitchen)\n"
                " (:objects cup1 - cup table1 - table s1 - spnge cup1 - cup jaco - manipulator)\n"
                " (:init (on cup1 table1) (free jaco) (onn cup1 table1) (on cup2 table1)\n"
                "        (on cup1) (on table1 cup1))\n"
                " (:goal (and (bound cup1 jaco) (free ?x))))");
  EXPECT_EQ(l->count(DiagId::DomainNameMismatch), 1u) << l->dump();
  EXPECT_EQ(l->count(DiagId::UndeclaredType), 1u);
  EXPECT_EQ(l->count(DiagId::DuplicateObject), 1u);
  EXPECT_EQ(l->count(DiagId::ObjectRedeclaresConstant), 1u);
  EXPECT_EQ(l->count(DiagId::UndeclaredPredicate), 1u);
  EXPECT_EQ(l->count(DiagId::UndeclaredObject), 1u);
  EXPECT_EQ(l->count(DiagId::WrongArity), 1u);
  EXPECT_EQ(l->count(DiagId::TypeMismatch), 2u);
  EXPECT_EQ(l->count(DiagId::UndeclaredVariable), 1u);
  EXPECT_NE(l->find(DiagId::UndeclaredObject)->message.find("'cup2'; did you mean 'cup1'"),
            std::string::npos);
}

}  // namespace
}  // namespace mdesc::sema

namespace mdesc::sema {
namespace {

// Thousands of the same kind of typo among thousands of names: every mistake is reported, but
// only the first kSuggestionBudget get a did-you-mean (each one compares against every name).
TEST(SemaCheck, SuggestionsAreBudgeted) {
  std::string preds, actions;
  for (int i = 0; i < 3000; ++i) {
    preds += " (pred-number-" + std::to_string(i) + " ?x)";
    actions += "(:action a" + std::to_string(i) + " :parameters (?x) :precondition (pred-numbr-" +
               std::to_string(i) + " ?x) :effect (pred-number-" + std::to_string(i) + " ?x))\n";
  }
  auto l = lint("(define (domain d) (:requirements :strips) (:predicates" + preds + ")\n" +
                actions + ")");
  ASSERT_EQ(l->count(diag::DiagId::UndeclaredPredicate), 3000u);
  std::size_t suggested = 0;
  for (const auto& d : l->diags.diagnostics())
    suggested += d.message.find("did you mean") != std::string::npos;
  EXPECT_EQ(suggested, kSuggestionBudget);
  EXPECT_NE(l->diags.diagnostics().front().message.find("did you mean 'pred-number-0'"),
            std::string::npos);
}

}  // namespace
}  // namespace mdesc::sema
