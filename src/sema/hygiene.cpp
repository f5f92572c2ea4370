// Hygiene warnings: declarations nobody uses and actions that cannot do what they say.
#include <fmt/format.h>
#include <unordered_map>

#include "checker.hpp"

namespace mdesc::sema {

using diag::DiagId;
using syntax::Formula;
using syntax::FormulaKind;

namespace {

/// "on ?o ?s" for a literal whose arguments are all variables or names; "" otherwise.
std::string atom_key(const Formula& f) {
  if (f.kind != FormulaKind::kAtom && f.kind != FormulaKind::kEquals) return {};
  std::string key = f.kind == FormulaKind::kEquals ? std::string("=") : f.head.key;
  for (const auto& t : f.args) {
    if (t.kind != syntax::Term::Kind::kVariable && t.kind != syntax::Term::Kind::kName) return {};
    key += ' ';
    key += t.name.key;
  }
  return key;
}

/// The literals of a formula's top-level conjunction (nested `and`s flattened): positive
/// atoms and negated atoms, keyed by atom_key.
struct Literals {
  std::unordered_map<std::string, const Formula*> positive;
  std::vector<std::pair<std::string, const Formula*>> negative;  // (key, the `not`)
};

Literals top_level_literals(const Formula& root) {
  Literals out;
  std::vector<const Formula*> stack{&root};
  while (!stack.empty()) {
    const Formula* f = stack.back();
    stack.pop_back();
    if (f->kind == FormulaKind::kAnd) {
      // Reverse so that the first literal of the file is met first.
      for (auto it = f->children.rbegin(); it != f->children.rend(); ++it) stack.push_back(it->get());
    } else if (f->kind == FormulaKind::kNot && !f->children.empty()) {
      if (std::string key = atom_key(*f->children[0]); !key.empty())
        out.negative.emplace_back(std::move(key), f);
    } else if (std::string key = atom_key(*f); !key.empty()) {
      out.positive.emplace(std::move(key), f);
    }
  }
  return out;
}

bool is_empty_effect(const Formula* f) {
  if (!f) return true;
  if (f->kind == FormulaKind::kEmpty) return true;
  return f->kind == FormulaKind::kAnd && f->children.empty();
}

}  // namespace

void Checker::check_action_hygiene(const syntax::Action& a) {
  for (std::size_t i = 0; i < a.params.size(); ++i) {
    if (action_.used[i]) continue;
    // A parameter named twice is already an error; uses go to the later one.
    bool repeated = false;
    for (std::size_t j = 0; j < a.params.size(); ++j)
      repeated = repeated || (j != i && a.params[j].name.key == a.params[i].name.key);
    if (repeated) continue;
    diags_.report(DiagId::UnusedParameter, a.params[i].name.range,
                  fmt::format("parameter '{}' of action '{}' is never used", a.params[i].name.text,
                              a.name.text));
  }
  if (a.precondition) {
    const Literals lits = top_level_literals(*a.precondition);
    for (const auto& [key, neg] : lits.negative) {
      auto it = lits.positive.find(key);
      if (it == lits.positive.end()) continue;
      diags_
          .report(DiagId::ContradictoryPrecondition, neg->range,
                  fmt::format("the precondition of '{}' requires both '{}' and its negation: the "
                              "action can never apply",
                              a.name.text, key))
          .note("the positive literal is here", it->second->range);
    }
  }
  if (is_empty_effect(a.effect.get())) {
    diags_.report(DiagId::ActionWithoutEffect, a.name.range,
                  a.effect ? fmt::format("action '{}' has an empty :effect", a.name.text)
                           : fmt::format("action '{}' has no :effect", a.name.text))
        .note("an action that changes nothing leaves the state as it was; executing it cannot "
              "make progress");
  } else {
    const Literals lits = top_level_literals(*a.effect);
    for (const auto& [key, neg] : lits.negative) {
      auto it = lits.positive.find(key);
      if (it == lits.positive.end()) continue;
      diags_
          .report(DiagId::AddDeleteSameAtom, neg->range,
                  fmt::format("the effect of '{}' both adds and deletes '{}'; the add wins",
                              a.name.text, key))
          .note("added here", it->second->range);
    }
  }
}

void Checker::check_unused_declarations() {
  const auto preds = t_.predicates();
  for (std::size_t i = 0; i < preds.size(); ++i) {
    if (predicate_used_[i]) continue;
    diags_.report(DiagId::UnusedPredicate, preds[i].name->range,
                  fmt::format("predicate '{}' is declared but never used", preds[i].name->text));
  }
  const auto attrs = t_.attributes();
  for (std::size_t i = 0; i < attrs.size(); ++i) {
    if (attribute_used_[i]) continue;
    diags_.report(DiagId::UnusedAttribute, attrs[i].decl->name.range,
                  fmt::format("attribute '{}' is declared but no :motion call uses it",
                              attrs[i].decl->name.text));
  }
}

}  // namespace mdesc::sema
