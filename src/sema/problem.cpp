// Problems: objects, :init facts and the goal, against the domain's tables.
#include <fmt/format.h>

#include "checker.hpp"
#include "suggest.hpp"
#include "typed_list.hpp"

namespace mdesc::sema {

using diag::DiagId;
using syntax::Formula;
using syntax::FormulaKind;
using syntax::Term;

void Checker::check_problem(const syntax::Problem& problem) {
  problem_ = &problem;
  requirements_.add(problem.requirements);

  if (problem.domain_name.range.valid() && problem.domain_name.key() != d_.name.key()) {
    diags_
        .report(DiagId::DomainNameMismatch, problem.domain_name.range,
                fmt::format("problem '{}' is for domain '{}', but is checked against domain '{}'",
                            problem.name.text(), problem.domain_name.text(), d_.name.text()))
        .note("the domain is declared here", d_.name.range);
  }

  auto types = resolve_typed_list(t_, problem.objects, &diags_, &suggest_, DiagId::DuplicateObject,
                                  {"object", ""});
  for (std::size_t i = 0; i < problem.objects.size(); ++i) {
    const auto& o = problem.objects[i];
    if (const ConstantInfo* c = t_.find_constant(o.name.key()); c && options_.hygiene) {
      diags_
          .report(DiagId::ObjectRedeclaresConstant, o.name.range,
                  fmt::format("object '{}' is already a constant of domain '{}'", o.name.text(),
                              d_.name.text()))
          .note("the constant is declared here", c->decl->name.range);
    }
    objects_.emplace(o.name.key(), std::move(types[i]));
  }

  for (const auto& fact : problem.init) {
    if (diags_.should_stop()) break;
    if (fact.fact) check_init_fact(*fact.fact);
  }
  if (problem.goal) check_formula(*problem.goal, Place::kGoal);
  flush_requirements(false);
  problem_ = nullptr;
}

void Checker::check_init_fact(const Formula& f) {
  const auto variables_not_allowed = [&](const Formula& atom) {
    for (const Term& t : atom.args)
      if (t.kind == Term::Kind::kVariable) {
        diags_.report(DiagId::NotAllowedHere, t.range,
                      fmt::format("an :init fact cannot hold the variable '{}'; facts name objects",
                                  t.name.text()));
        return true;
      }
    return false;
  };
  switch (f.kind) {
    case FormulaKind::kAtom: {
      if (variables_not_allowed(f)) return;
      const SignatureInfo* sig = t_.find_predicate(f.head.key());
      if (!sig) {
        diags_.report(DiagId::UndeclaredPredicate, f.head.range,
                      fmt::format("undeclared predicate '{}'{}", f.head.text(),
                                  suggest_.did_you_mean(f.head.key(), NameKind::kPredicate)));
        for (const Term& t : f.args) check_term(t);
        return;
      }
      if (sig->derived) {
        diags_
            .report(DiagId::DerivedInEffect, f.head.range,
                    fmt::format("'{}' is a derived predicate: its value follows from its rule and "
                                "cannot be given in :init",
                                f.head.text()))
            .note("its rule is declared here", sig->name->range);
        return;
      }
      check_atom_arguments(f, *sig, "predicate");
      return;
    }
    case FormulaKind::kNot:
      // Negative facts are what the closed world assumes anyway; tolerated, but checked.
      if (!f.children.empty() && f.children[0]->kind == FormulaKind::kAtom)
        return check_init_fact(*f.children[0]);
      break;
    case FormulaKind::kEquals:
    case FormulaKind::kCompare:
      // (= (fuel truck1) 5): a function value.
      if (f.args.size() == 2 && f.args[0].kind == Term::Kind::kFunction) {
        check_function_term(f.args[0]);
        if (f.args[1].kind != Term::Kind::kNumber) check_term(f.args[1]);
        return;
      }
      break;
    case FormulaKind::kAnd:
      for (const auto& c : f.children) check_init_fact(*c);
      return;
    default:
      break;
  }
  diags_.report(DiagId::NotAllowedHere, f.range,
                "an :init entry must be a ground atom, e.g. (on cup1 table1), or a function value, "
                "e.g. (= (total-cost) 0)");
}

}  // namespace mdesc::sema
