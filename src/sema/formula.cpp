// Formulas and terms: preconditions, effects, goals, derived-predicate bodies.
#include <fmt/format.h>

#include <algorithm>

#include "checker.hpp"
#include "mdesc/source/enum_names.hpp"
#include "suggest.hpp"
#include "typed_list.hpp"

namespace mdesc::sema {

using diag::DiagId;
using syntax::Formula;
using syntax::FormulaKind;
using syntax::Term;

namespace {

// In the order of Place.
constexpr auto kPlaceNames = source::enum_names<Place>(
    {"a precondition", "an effect", "a goal", "a derived predicate's body"}, "here");

std::string_view place_name(Place p) { return kPlaceNames.name_of(p); }

bool is_condition(Place p) { return p != Place::kEffect; }

bool is_arithmetic(std::string_view op) { return op == "+" || op == "-" || op == "*" || op == "/"; }

bool looks_numeric(std::string_view s) {
  std::size_t i = (!s.empty() && (s[0] == '-' || s[0] == '+')) ? 1 : 0;
  if (i < s.size() && s[i] == '.') ++i;
  return i < s.size() && s[i] >= '0' && s[i] <= '9';
}

}  // namespace

std::string plural(std::size_t n, std::string_view word) {
  return n == 1 ? fmt::format("1 {}", word) : fmt::format("{} {}s", n, word);
}

void Checker::mark_uses(const Formula& f) {
  if (f.kind == FormulaKind::kAtom)
    if (const SignatureInfo* sig = t_.find_predicate(f.head.key()))
      predicate_used_[t_.predicate_index(sig)] = 1;
  for (const Term& t : f.args) mark_nested_uses(t);
  for (const auto& c : f.children) mark_uses(*c);
}

void Checker::not_allowed(const Formula& f, std::string_view what, Place place) {
  diags_.report(DiagId::NotAllowedHere, f.head.range.valid() ? f.head.range : f.range,
                fmt::format("{} cannot stand in {}", what, place_name(place)));
  mark_uses(f);
}

void Checker::check_formula(const Formula& f, Place place) {
  const bool condition = is_condition(place);
  switch (f.kind) {
    case FormulaKind::kAtom:
      check_atom(f, place);
      return;
    case FormulaKind::kEmpty:
      return;
    case FormulaKind::kEquals:
      if (!condition) return not_allowed(f, "'=' (a comparison)", place);
      need(Feature::kEquality, f.head.range.valid() ? f.head.range : f.range);
      for (const Term& t : f.args) check_term(t);
      return;
    case FormulaKind::kAnd:
      for (const auto& c : f.children) check_formula(*c, place);
      return;
    case FormulaKind::kNot: {
      const Formula* child = f.children.empty() ? nullptr : f.children.front();
      if (!child) return;
      if (!condition) {
        if (child->kind != FormulaKind::kAtom)
          return not_allowed(*child, "a negated non-atom", place);
      } else if (child->kind == FormulaKind::kAtom) {
        need(Feature::kNegativePreconditions, f.range);
      } else if (child->kind != FormulaKind::kEquals) {
        // (not (and ...)) is a disjunction in disguise.
        need(Feature::kDisjunctivePreconditions, f.range);
      }
      check_formula(*child, place);
      return;
    }
    case FormulaKind::kOr:
    case FormulaKind::kImply:
      if (!condition) return not_allowed(f, f.kind == FormulaKind::kOr ? "'or'" : "'imply'", place);
      need(Feature::kDisjunctivePreconditions, f.head.range.valid() ? f.head.range : f.range);
      for (const auto& c : f.children) check_formula(*c, place);
      return;
    case FormulaKind::kExists:
    case FormulaKind::kForall: {
      const bool exists = f.kind == FormulaKind::kExists;
      if (!condition && exists) return not_allowed(f, "'exists'", place);
      const SourceRange where = f.head.range.valid() ? f.head.range : f.range;
      need(!condition ? Feature::kConditionalEffects
           : exists   ? Feature::kExistentialPreconditions
                      : Feature::kUniversalPreconditions,
           where);
      const std::size_t depth = scope_.size();
      const std::string who = owner();
      push_variables(f.vars, who, "variable");
      for (const auto& v : f.vars)
        if (!v.types.empty()) need(Feature::kTyping, v.type_range.valid() ? v.type_range : where);
      for (const auto& c : f.children) check_formula(*c, place);
      scope_.resize(depth);
      return;
    }
    case FormulaKind::kWhen:
      if (condition) return not_allowed(f, "'when' (a conditional effect)", place);
      need(Feature::kConditionalEffects, f.head.range.valid() ? f.head.range : f.range);
      if (!f.children.empty()) check_formula(*f.children[0], Place::kPrecondition);
      if (f.children.size() > 1) check_formula(*f.children[1], Place::kEffect);
      return;
    case FormulaKind::kCompare:
      if (!condition)
        return not_allowed(f, fmt::format("'{}' (a comparison)", f.head.text()), place);
      need(Feature::kNumericFluents, f.head.range.valid() ? f.head.range : f.range);
      for (const Term& t : f.args) check_numeric(t);
      return;
    case FormulaKind::kTimed:       // (at start F), (over all F): F as if untimed
    case FormulaKind::kPreference:  // PDDL3 (preference NAME F)
      for (const auto& c : f.children) check_formula(*c, place);
      return;
    case FormulaKind::kAssign: {
      if (condition)
        return not_allowed(f, fmt::format("'{}' (a numeric effect)", f.head.text()), place);
      // (increase (total-cost) N) is all that :action-costs allows.
      const bool cost = f.head.key() == "increase" && !f.args.empty() &&
                        f.args[0].kind == Term::Kind::kFunction &&
                        f.args[0].name.key() == "total-cost" && f.args[0].args.empty();
      // An undeclared target is its own diagnostic; which requirement it needs is moot.
      const bool known_target = !f.args.empty() && f.args[0].kind == Term::Kind::kFunction &&
                                t_.find_function(f.args[0].name.key());
      if (known_target)
        need(cost ? Feature::kActionCosts : Feature::kNumericFluents,
             f.head.range.valid() ? f.head.range : f.range);
      for (const Term& t : f.args) check_numeric(t);
      return;
    }
  }
}

void Checker::check_atom(const Formula& f, Place place) {
  const SignatureInfo* sig = t_.find_predicate(f.head.key());
  if (!sig) {
    // Geometric predicates: a descriptor used as a condition (`(reachable ?c top)`).
    if (const auto* d = find_descriptor(f.head.key())) {
      if (d->is_gate && is_condition(place) && action_.action) {
        check_geometric_precondition(f);
      } else {
        auto& diag = diags_.report(
            DiagId::DescriptorInPrecondition, f.head.range,
            d->is_gate ? fmt::format("the geometric test '{}' cannot stand in {}", d->name,
                                     place_name(place))
                       : fmt::format("'{}' is a motion descriptor, not a condition: it belongs "
                                     "in the action's :motion",
                                     d->name));
        if (!d->is_gate) diag.note("only gates such as 'reachable' may stand in a precondition");
      }
      return;
    }
    auto& d = diags_.report(DiagId::UndeclaredPredicate, f.head.range,
                            fmt::format("undeclared predicate '{}'{}", f.head.text(),
                                        suggest_.did_you_mean(f.head.key(), NameKind::kPredicate)));
    if (t_.find_type(f.head.key()) && f.args.size() == 1)
      d.note(
          fmt::format("'{}' is a type; to require it, type the parameter ('?x - {}') or "
                      "declare the predicate ({} ?x) in (:predicates ...)",
                      f.head.text(), f.head.key(), f.head.key()));
    else if (t_.predicates().empty())
      d.note("the domain declares no predicates; declare them in (:predicates ...)");
    // The arguments may hold mistakes of their own (an undeclared ?variable).
    for (const Term& t : f.args) check_term(t);
    return;
  }
  predicate_used_[t_.predicate_index(sig)] = 1;
  if (place == Place::kEffect && sig->derived) {
    diags_
        .report(DiagId::DerivedInEffect, f.head.range,
                fmt::format("'{}' is a derived predicate: actions cannot change it", f.head.text()))
        .note("its value follows from its (:derived ...) rule", sig->name->range);
  }
  check_atom_arguments(f, *sig, "predicate");
}

void Checker::check_atom_arguments(const Formula& f, const SignatureInfo& sig,
                                   std::string_view what) {
  // Paper-style nested terms were diagnosed by the parser; counting their arguments would
  // only repeat that diagnostic as an arity error.
  for (const Term& t : f.args)
    if (t.kind == Term::Kind::kNested) {
      for (const Term& u : f.args) mark_nested_uses(u);
      return;
    }
  if (f.args.size() != sig.params.size()) {
    for (const Term& t : f.args) check_term(t);
    auto& d = diags_.report(DiagId::WrongArity, f.range,
                            fmt::format("{} '{}' takes {}, but {} given", what, f.head.text(),
                                        plural(sig.params.size(), "argument"),
                                        f.args.size() == 1 ? std::string("1 is")
                                                           : fmt::format("{} are", f.args.size())));
    d.note(fmt::format("'{}' is declared here with {}", sig.name->text(),
                       plural(sig.params.size(), "parameter")),
           sig.range);
    return;
  }
  for (std::size_t i = 0; i < f.args.size(); ++i) {
    const Term& arg = f.args[i];
    const TypeSet* actual = check_term(arg);
    if (!actual) continue;
    const TypeSet& expected = sig.param_types[i];
    if (argument_fits(arg, *actual, expected)) continue;
    auto& d = diags_.report(
        DiagId::TypeMismatch, arg.range,
        fmt::format("argument {} of '{}' must be {}, but '{}' is {}", i + 1, f.head.text(),
                    a_type(expected), arg.name.text(), a_type(*actual)));
    d.note(fmt::format("parameter {} of '{}' is declared here", sig.params[i].name.text(),
                       sig.name->text()),
           sig.params[i].type_range.valid() ? sig.params[i].type_range : sig.params[i].name.range);
  }
}

void Checker::mark_nested_uses(const Term& t) {
  if (t.kind == Term::Kind::kVariable) {
    if (const Binding* b = lookup(t.name.key()); b && b->param >= 0)
      action_.used[static_cast<std::size_t>(b->param)] = 1;
  }
  for (const Term& u : t.args) mark_nested_uses(u);
}

const TypeSet* Checker::check_term(const Term& t) {
  switch (t.kind) {
    case Term::Kind::kVariable: {
      const Binding* b = lookup(t.name.key());
      if (!b) {
        std::vector<std::string_view> names;
        for (const auto& s : scope_) names.push_back(s.key);
        const bool wildcard = t.name.key().size() > 1 && t.name.key()[1] == '_';
        std::string message =
            action_.action ? fmt::format("'{}' is not a parameter of action '{}'", t.name.text(),
                                         action_.action->name.text())
            : derived_     ? fmt::format("'{}' is not a variable of derived predicate '{}'",
                                         t.name.text(), derived_->head.name.text())
                           : fmt::format("'{}' is not bound by a quantifier", t.name.text());
        if (!wildcard) message += suggest_.did_you_mean_variable(t.name.key(), names);
        auto& d = diags_.report(DiagId::UndeclaredVariable, t.range, std::move(message));
        note_scope(d);
        if (wildcard)
          d.note(
              fmt::format("PDDL has no wildcard variables; to mean 'some object', quantify "
                          "it: (exists ({}) ...)",
                          t.name.text()));
        return nullptr;
      }
      if (b->param >= 0) action_.used[static_cast<std::size_t>(b->param)] = 1;
      return &b->types;
    }
    case Term::Kind::kName: {
      if (looks_numeric(t.name.text())) {
        diags_.report(DiagId::NotAllowedHere, t.range,
                      "a number cannot be an argument of a predicate; arguments are ?variables "
                      "or objects");
        return nullptr;
      }
      if (problem_) {
        if (auto it = objects_.find(t.name.key()); it != objects_.end()) return &it->second;
      }
      if (const ConstantInfo* c = t_.find_constant(t.name.key())) return &c->types;
      if (object_names_.empty()) {
        // Constants in declaration order, then the problem's objects sorted (deterministic).
        object_names_ = t_.constant_names();
        const auto first_object = object_names_.size();
        for (const auto& entry : objects_) object_names_.push_back(entry.first);
        std::sort(object_names_.begin() + static_cast<std::ptrdiff_t>(first_object),
                  object_names_.end());
      }
      const std::string hint = suggest_.did_you_mean(t.name.key(), object_names_);
      auto& d =
          diags_.report(DiagId::UndeclaredObject, t.range,
                        problem_ ? fmt::format("unknown object '{}'{}", t.name.text(), hint)
                                 : fmt::format("undeclared constant '{}'{}", t.name.text(), hint));
      d.note(problem_
                 ? "declare it in the problem's (:objects ...) or the domain's (:constants ...)"
                 : "an object named in a domain must be declared in (:constants ...)");
      return nullptr;
    }
    case Term::Kind::kNumber:
      diags_.report(DiagId::NotAllowedHere, t.range,
                    "a number cannot be an argument of a predicate; arguments are ?variables "
                    "or objects");
      return nullptr;
    case Term::Kind::kFunction:
      check_function_term(t);
      return nullptr;
    case Term::Kind::kNested:
      mark_nested_uses(t);
      return nullptr;
  }
  return nullptr;
}

void Checker::check_numeric(const Term& t) {
  switch (t.kind) {
    case Term::Kind::kNumber:
      return;
    case Term::Kind::kFunction:
      if (is_arithmetic(t.name.key())) {
        for (const Term& u : t.args) check_numeric(u);
        return;
      }
      check_function_term(t);
      return;
    case Term::Kind::kVariable:
      // ?duration and object-valued arguments; anything else is caught by lookup.
      check_term(t);
      return;
    case Term::Kind::kName:
      // A 0-ary function written without parentheses is a common slip, but still a name.
      if (t_.find_function(t.name.key())) return;
      check_term(t);
      return;
    case Term::Kind::kNested:
      mark_nested_uses(t);
      return;
  }
}

void Checker::check_function_term(const Term& t) {
  const SignatureInfo* sig = t_.find_function(t.name.key());
  if (!sig) {
    auto& d =
        diags_.report(DiagId::UndeclaredFunction, t.name.range.valid() ? t.name.range : t.range,
                      fmt::format("undeclared function '{}'{}", t.name.text(),
                                  suggest_.did_you_mean(t.name.key(), NameKind::kFunction)));
    if (suggest_.names(NameKind::kFunction).empty())
      d.note("declare it in (:functions ...), e.g. (:functions (total-cost) - number)");
    for (const Term& u : t.args) check_term(u);
    return;
  }
  if (t.args.size() != sig->params.size()) {
    for (const Term& u : t.args) check_term(u);
    diags_
        .report(DiagId::WrongArity, t.range,
                fmt::format("function '{}' takes {}, but {} given", t.name.text(),
                            plural(sig->params.size(), "argument"),
                            t.args.size() == 1 ? std::string("1 is")
                                               : fmt::format("{} are", t.args.size())))
        .note(fmt::format("'{}' is declared here with {}", sig->name->text(),
                          plural(sig->params.size(), "parameter")),
              sig->range);
    return;
  }
  for (std::size_t i = 0; i < t.args.size(); ++i) {
    const Term& arg = t.args[i];
    const TypeSet* actual = check_term(arg);
    if (!actual) continue;
    if (argument_fits(arg, *actual, sig->param_types[i])) continue;
    diags_.report(
        DiagId::TypeMismatch, arg.range,
        fmt::format("argument {} of '{}' must be {}, but '{}' is {}", i + 1, t.name.text(),
                    a_type(sig->param_types[i]), arg.name.text(), a_type(*actual)));
  }
}

bool Checker::argument_fits(const Term& arg, const TypeSet& actual, const TypeSet& expected) const {
  // A constant or object has exactly its declared type; a variable of a wider type may still
  // hold a value of the expected one (the atom is then false for the others).
  return arg.kind == Term::Kind::kName ? t_.subsumed(actual, expected)
                                       : t_.compatible(actual, expected);
}

std::string Checker::a_type(const TypeSet& types) const {
  if (types.size() != 1) return "one of " + t_.describe(types);
  const std::string name = t_.describe(types);
  const bool vowel =
      !name.empty() && std::string_view("aeiou").find(name[0]) != std::string_view::npos;
  return (vowel ? "an " : "a ") + name;
}

}  // namespace mdesc::sema
