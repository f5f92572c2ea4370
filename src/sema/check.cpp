#include "mdesc/sema/check.hpp"

#include <fmt/format.h>

#include "checker.hpp"
#include "suggest.hpp"
#include "typed_list.hpp"

namespace mdesc::sema {

using diag::DiagId;

Checker::Checker(const source::SourceManager& sm, const DomainModel& tables,
                 diag::DiagnosticEngine& diags, const CheckOptions& options)
    : sm_(sm), t_(tables), d_(tables.domain()), diags_(diags), options_(options), suggest_(tables) {
  requirements_.add(d_.requirements);
  predicate_used_.assign(t_.predicates().size(), 0);
  for (const auto& d : descriptor::all_descriptors()) descriptors_.emplace(d.name, &d);
  attribute_used_.assign(t_.attributes().size(), 0);
}

// ---------------------------------------------------------------------------------------
// Scopes

void Checker::push_variables(std::span<const syntax::TypedName> vars, std::string_view owner,
                             std::string_view what) {
  // Into a vector kept from list to list: one per action was a malloc per action.
  list_types_.clear();
  resolve_typed_list_into(list_types_, t_, vars, &diags_, &suggest_, DiagId::DuplicateParameter,
                          {what, owner});
  for (std::size_t i = 0; i < vars.size(); ++i)
    scope_.push_back(Binding{vars[i].name.key(), &vars[i], std::move(list_types_[i]), -1});
}

const Binding* Checker::lookup(std::string_view key) const {
  for (auto it = scope_.rbegin(); it != scope_.rend(); ++it)
    if (it->key == key) return &*it;
  return nullptr;
}

std::string Checker::owner() const {
  if (action_.action) return fmt::format("action '{}'", action_.action->name.text());
  if (derived_) return fmt::format("derived predicate '{}'", derived_->head.name.text());
  return "the goal";
}

void Checker::note_scope(diag::Diagnostic& d) const {
  if (action_.action) {
    const auto& a = *action_.action;
    d.note(a.params.empty()
               ? fmt::format("action '{}' has no parameters", a.name.text())
               : fmt::format("parameters of '{}' are {}", a.name.text(), list_names(a.params)),
           a.params_range);
  } else if (derived_) {
    d.note(fmt::format("variables of '{}' are {}", derived_->head.name.text(),
                       list_names(derived_->head.params)),
           derived_->head.range);
  }
}

// ---------------------------------------------------------------------------------------
// Requirements: each missing flag is reported once, at its first use, with a fix-it that
// adds it to (:requirements ...) (or adds the section with every missing flag).

void Checker::need(Feature f, SourceRange where) {
  if (requirements_.has(f)) return;
  auto& slot = missing_[static_cast<std::size_t>(f)];
  if (slot.valid()) return;
  slot = where;
  missing_order_.push_back(f);
}

void Checker::flush_requirements(bool domain_fixits) {
  // Where a new flag goes: before the ')' of (:requirements ...), or a new section right
  // after (domain NAME). Only when the text there is exactly what we expect.
  std::optional<source::SourceRange> insert_flag, insert_section;
  if (domain_fixits && d_.file != source::kNoFile) {
    std::string_view text = sm_.text(d_.file);
    if (d_.requirements_range.valid()) {
      const std::uint32_t close = d_.requirements_range.end - 1;
      if (d_.requirements_range.end > 0 && close < text.size() && text[close] == ')')
        insert_flag = source::SourceRange{d_.file, close, close};
    } else if (d_.name.range.valid()) {
      std::uint32_t i = d_.name.range.end;
      while (i < text.size() && (text[i] == ' ' || text[i] == '\t')) ++i;
      if (i < text.size() && text[i] == ')')
        insert_section = source::SourceRange{d_.file, i + 1, i + 1};
    }
  }
  std::string all_flags = ":strips";
  for (Feature f : missing_order_) {
    all_flags += ' ';
    all_flags += requirement_flag(f);
  }
  bool section_fix_given = false;
  for (Feature f : missing_order_) {
    const SourceRange where = missing_[static_cast<std::size_t>(f)];
    auto& d = diags_.report(DiagId::MissingRequirement, where,
                            fmt::format("{} used without the requirement '{}'",
                                        feature_description(f), requirement_flag(f)));
    if (insert_flag) {
      d.fixit(*insert_flag, fmt::format(" {}", requirement_flag(f)));
      d.note(fmt::format("add '{}' to (:requirements ...)", requirement_flag(f)),
             d_.requirements_range);
    } else if (insert_section && !section_fix_given) {
      section_fix_given = true;
      d.fixit(*insert_section, fmt::format("\n  (:requirements {})", all_flags));
      d.note(
          fmt::format("the domain has no (:requirements ...); add (:requirements {})", all_flags));
    } else if (domain_fixits) {
      d.note(fmt::format("add '{}' to the domain's (:requirements ...)", requirement_flag(f)));
    } else {
      d.note(fmt::format("add '{}' to the (:requirements ...) of domain '{}'", requirement_flag(f),
                         d_.name.text()));
    }
  }
  missing_order_.clear();
}

// ---------------------------------------------------------------------------------------
// Domain

// A typed list needs :typing: its first typed entry is where to say so.
void Checker::need_typing_for(std::span<const syntax::TypedName> list) {
  for (const auto& e : list)
    if (!e.types.empty()) {
      need(Feature::kTyping, e.type_range.valid() ? e.type_range : e.name.range);
      return;
    }
}

void Checker::check_domain() {
  check_declarations();
  for (const auto& a : d_.actions) {
    if (diags_.should_stop()) break;
    check_action(a);
  }
  finish_domain();
}

void Checker::check_declarations() {
  // A (:types ...) section needs :typing; it is the first place to say so.
  if (!d_.types.empty()) need(Feature::kTyping, d_.types.front().name.range);
  need_typing_for(d_.constants);
  for (const auto& p : d_.predicates) need_typing_for(p.params);
  for (const auto& f : d_.functions) {
    need_typing_for(f.params);
    need(f.name.key() == "total-cost" && f.params.empty() ? Feature::kActionCosts
                                                          : Feature::kNumericFluents,
         f.name.range);
  }
  if (!d_.attributes.empty()) need(Feature::kMotionDescriptors, d_.attributes.front().name.range);

  for (const auto& dd : d_.derived) {
    need(Feature::kDerivedPredicates, dd.range);
    derived_ = &dd;
    const std::string who = owner();
    scope_.clear();
    push_variables(dd.head.params, who, "parameter");
    need_typing_for(dd.head.params);
    if (const SignatureInfo* sig = t_.find_predicate(dd.head.name.key())) {
      predicate_used_[t_.predicate_index(sig)] = 1;
      if (sig->params.size() != dd.head.params.size())
        diags_
            .report(DiagId::WrongArity, dd.head.name.range,
                    fmt::format("derived predicate '{}' has {} parameters here but {} in "
                                ":predicates",
                                dd.head.name.text(), dd.head.params.size(), sig->params.size()))
            .note(fmt::format("'{}' is declared here with {}", sig->name->text(),
                              plural(sig->params.size(), "parameter")),
                  sig->name->range);
    } else {
      diags_
          .report(DiagId::UndeclaredPredicate, dd.head.name.range,
                  fmt::format("derived predicate '{}' is not declared in :predicates{}",
                              dd.head.name.text(),
                              suggest_.did_you_mean(dd.head.name.key(), NameKind::kPredicate)))
          .note("declare it in (:predicates ...) like any other predicate");
    }
    if (dd.body) check_formula(*dd.body, Place::kDerivedBody);
    derived_ = nullptr;
  }
}

void Checker::check_action(const syntax::Action& a) {
  action_.action = &a;
  action_.used.assign(a.params.size(), 0);
  const std::string who = owner();
  scope_.clear();
  push_variables(a.params, who, "parameter");
  need_typing_for(a.params);
  for (std::size_t i = 0; i < a.params.size(); ++i) scope_[i].param = static_cast<int>(i);
  if (a.durative) {
    need(Feature::kDurativeActions, a.name_range.valid() ? a.name_range : a.name.range);
    // `?duration` is bound in every durative action.
    scope_.push_back(Binding{"?duration", nullptr, {kObjectType}, -1});
  }
  infer_parameter_types(a.precondition);
  if (a.precondition) check_formula(*a.precondition, Place::kPrecondition);
  if (a.effect) check_formula(*a.effect, Place::kEffect);
  if (a.motion) {
    need(Feature::kMotionDescriptors,
         a.motion->keyword.valid() ? a.motion->keyword : a.motion->range);
    check_motion(*a.motion);
  }
  if (options_.hygiene) check_action_hygiene(a);
  action_.action = nullptr;
}

void Checker::finish_domain() {
  scope_.clear();
  flush_requirements(true);
  if (options_.hygiene) check_unused_declarations();
}

// ---------------------------------------------------------------------------------------
// Entry points

bool check_domain(const source::SourceManager& sm, const syntax::Domain& domain,
                  diag::DiagnosticEngine& diags, const CheckOptions& options) {
  const std::size_t errors_before = diags.error_count();
  check_domain_model(sm, domain, diags, options);
  return diags.error_count() == errors_before;
}

DomainModel check_domain_model(const source::SourceManager& sm, const syntax::Domain& domain,
                               diag::DiagnosticEngine& diags, const CheckOptions& options) {
  DomainModel model = DomainModel::build(domain, &diags);
  Checker(sm, model, diags, options).check_domain();
  return model;
}

bool check_problem(const source::SourceManager& sm, const syntax::Domain& domain,
                   const syntax::Problem& problem, diag::DiagnosticEngine& diags,
                   const CheckOptions& options) {
  return check_problem(sm, DomainModel::build(domain, nullptr), problem, diags, options);
}

bool check_problem(const source::SourceManager& sm, const DomainModel& model,
                   const syntax::Problem& problem, diag::DiagnosticEngine& diags,
                   const CheckOptions& options) {
  const std::size_t errors_before = diags.error_count();
  Checker(sm, model, diags, options).check_problem(problem);
  return diags.error_count() == errors_before;
}

}  // namespace mdesc::sema
