// Hygiene warnings: declarations nobody uses and actions that cannot do what they say.
#include <fmt/format.h>

#include "checker.hpp"

namespace mdesc::sema {

using diag::DiagId;
using syntax::Formula;
using syntax::FormulaKind;

namespace {

/// A positive or negated literal whose arguments are all variables or names.
bool plain_literal(const Formula& f) {
  if (f.kind != FormulaKind::kAtom && f.kind != FormulaKind::kEquals) return false;
  for (const auto& t : f.args)
    if (t.kind != syntax::Term::Kind::kVariable && t.kind != syntax::Term::Kind::kName)
      return false;
  return true;
}

bool same_atom(const Formula& a, const Formula& b) {
  if (a.kind != b.kind || a.args.size() != b.args.size()) return false;
  if (a.kind == FormulaKind::kAtom && a.head.key() != b.head.key()) return false;
  for (std::size_t i = 0; i < a.args.size(); ++i)
    if (a.args[i].name.key() != b.args[i].name.key()) return false;
  return true;
}

/// "on ?o ?s", for messages.
std::string atom_text(const Formula& f) {
  std::string s(f.kind == FormulaKind::kEquals ? std::string_view("=") : f.head.key());
  for (const auto& t : f.args) {
    s += ' ';
    s += t.name.key();
  }
  return s;
}

/// Pairs (negation, positive literal) of the same atom in a formula's top-level conjunction
/// (nested `and`s flattened), in file order of the negations. Conjunctions are short, so a
/// pairwise comparison beats building keys.
template <class Report>
void contradicting_literals(const Formula& root, std::vector<const Formula*>& stack,
                            std::vector<const Formula*>& positive,
                            std::vector<const Formula*>& negative, Report&& report) {
  positive.clear();
  negative.clear();
  stack.assign(1, &root);
  while (!stack.empty()) {
    const Formula* f = stack.back();
    stack.pop_back();
    if (f->kind == FormulaKind::kAnd) {
      // Reverse so that the first literal of the file is met first.
      for (auto it = f->children.rbegin(); it != f->children.rend(); ++it) stack.push_back(*it);
    } else if (f->kind == FormulaKind::kNot && !f->children.empty()) {
      if (plain_literal(*f->children[0])) negative.push_back(f);
    } else if (plain_literal(*f)) {
      positive.push_back(f);
    }
  }
  for (const Formula* neg : negative)
    for (const Formula* pos : positive)
      if (same_atom(*neg->children[0], *pos)) {
        report(*neg, *pos);
        break;
      }
}

bool is_empty_effect(const Formula* f) {
  if (!f) return true;
  // A formula the parser could not read (and reported) is not an empty one.
  if (f->kind == FormulaKind::kEmpty) return !f->recovered;
  return f->kind == FormulaKind::kAnd && f->children.empty();
}

}  // namespace

void Checker::check_action_hygiene(const syntax::Action& a) {
  for (std::size_t i = 0; i < a.params.size(); ++i) {
    if (action_.used[i]) continue;
    // A parameter named twice is already an error; uses go to the later one.
    bool repeated = false;
    for (std::size_t j = 0; j < a.params.size(); ++j)
      repeated = repeated || (j != i && a.params[j].name.key() == a.params[i].name.key());
    if (repeated) continue;
    diags_.report(DiagId::UnusedParameter, a.params[i].name.range,
                  fmt::format("parameter '{}' of action '{}' is never used",
                              a.params[i].name.text(), a.name.text()));
  }
  // An atom and its negation in one conjunction: reported at the negation.
  const auto report_pairs = [&](const Formula& root, DiagId id, auto message, const char* note) {
    contradicting_literals(
        root, formula_stack_, positive_, negative_, [&](const Formula& neg, const Formula& pos) {
          diags_.report(id, neg.range, message(atom_text(pos))).note(note, pos.range);
        });
  };
  if (a.precondition)
    report_pairs(
        *a.precondition, DiagId::ContradictoryPrecondition,
        [&](const std::string& atom) {
          return fmt::format(
              "the precondition of '{}' requires both '{}' and its negation: the "
              "action can never apply",
              a.name.text(), atom);
        },
        "the positive literal is here");
  if (is_empty_effect(a.effect)) {
    diags_
        .report(DiagId::ActionWithoutEffect, a.name.range,
                a.effect ? fmt::format("action '{}' has an empty :effect", a.name.text())
                         : fmt::format("action '{}' has no :effect", a.name.text()))
        .note(
            "an action that changes nothing leaves the state as it was; executing it cannot "
            "make progress");
  } else {
    report_pairs(
        *a.effect, DiagId::AddDeleteSameAtom,
        [&](const std::string& atom) {
          return fmt::format("the effect of '{}' both adds and deletes '{}'; the add wins",
                             a.name.text(), atom);
        },
        "added here");
  }
}

void Checker::check_unused_declarations() {
  const auto preds = t_.predicates();
  for (std::size_t i = 0; i < preds.size(); ++i) {
    if (predicate_used_[i]) continue;
    diags_.report(DiagId::UnusedPredicate, preds[i].name->range,
                  fmt::format("predicate '{}' is declared but never used", preds[i].name->text()));
  }
  const auto attrs = t_.attributes();
  for (std::size_t i = 0; i < attrs.size(); ++i) {
    if (attribute_used_[i]) continue;
    diags_.report(DiagId::UnusedAttribute, attrs[i].decl->name.range,
                  fmt::format("attribute '{}' is declared but no :motion call uses it",
                              attrs[i].decl->name.text()));
  }
}

}  // namespace mdesc::sema
