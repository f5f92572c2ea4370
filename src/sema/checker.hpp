#pragma once
// The semantic checker shared by check_domain and check_problem: scopes, formula and term
// checks, requirement bookkeeping, motion calls and hygiene. Internal to the sema module.

#include <array>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "mdesc/descriptor/registry.hpp"
#include "mdesc/diag/diagnostic.hpp"
#include "mdesc/sema/check.hpp"
#include "mdesc/sema/domain_model.hpp"
#include "requirements.hpp"
#include "suggest.hpp"

namespace mdesc::sema {

/// Where a formula stands; decides which constructs are allowed and which requirement each
/// construct needs.
enum class Place : std::uint8_t { kPrecondition, kEffect, kGoal, kDerivedBody };

/// A name in scope: an action parameter, a quantified variable, a derived predicate's variable.
struct Binding {
  std::string_view key;
  const syntax::TypedName* decl = nullptr;
  TypeSet types;
  int param = -1;  ///< index of the action parameter; -1 for other variables
};

/// A motion-descriptor call, from `:motion` or written as a geometric precondition.
struct CallArg {
  syntax::MotionArg::Kind kind = syntax::MotionArg::Kind::kName;
  const syntax::Name* name = nullptr;
  double number = 0;
  SourceRange range;
};
struct CallView {
  const syntax::Name* descriptor = nullptr;
  std::span<const CallArg> args;  ///< into Checker::call_args_ (calls do not nest)
  SourceRange range;
};

/// "1 parameter", "2 parameters".
std::string plural(std::size_t n, std::string_view word);

class Checker {
 public:
  Checker(const source::SourceManager& sm, const DomainModel& tables, diag::DiagnosticEngine& diags,
          const CheckOptions& options);

  /// Every check of a domain (the tables have already reported the declaration checks):
  /// check_declarations, check_action for each action, finish_domain.
  void check_domain();
  /// The parts of check_domain, for a check that runs while the actions are being parsed.
  /// check_action reads nothing of the domain's action list.
  void check_declarations();
  void check_action(const syntax::Action& action);
  void finish_domain();
  /// Every check of a problem against the domain of the tables.
  void check_problem(const syntax::Problem& problem);

 private:
  // ---- scopes and context
  struct ActionContext {
    const syntax::Action* action = nullptr;
    std::vector<char> used;
  };
  void need_typing_for(std::span<const syntax::TypedName> list);
  /// Brings `vars` into scope; `what` names them in messages ("parameter", "variable").
  void push_variables(std::span<const syntax::TypedName> vars, std::string_view owner,
                      std::string_view what);
  const Binding* lookup(std::string_view key) const;
  /// "action 'pick'", "derived predicate 'above'", "the goal".
  std::string owner() const;
  void note_scope(diag::Diagnostic& d) const;

  // ---- formulas (formula.cpp)
  void check_formula(const syntax::Formula& f, Place place);
  void check_atom(const syntax::Formula& f, Place place);
  void check_atom_arguments(const syntax::Formula& f, const SignatureInfo& sig,
                            std::string_view what);
  /// The types a term can have; null when unknown (already diagnosed or not an object). The
  /// pointer is valid until the scope changes.
  const TypeSet* check_term(const syntax::Term& t);
  void check_numeric(const syntax::Term& t);
  bool argument_fits(const syntax::Term& arg, const TypeSet& actual, const TypeSet& expected) const;
  /// "a cup", "an object", "one of (either cup table)".
  std::string a_type(const TypeSet& types) const;
  void check_function_term(const syntax::Term& t);
  void mark_nested_uses(const syntax::Term& t);
  /// Marks the predicates and parameters `f` refers to as used, without checking anything:
  /// for constructs already reported as misplaced, so that they cause no "unused" warnings.
  void mark_uses(const syntax::Formula& f);
  void not_allowed(const syntax::Formula& f, std::string_view what, Place place);
  void need(Feature f, SourceRange where);
  void flush_requirements(bool domain_fixits);

  // ---- motion (motion.cpp)
  const descriptor::DescriptorInfo* find_descriptor(std::string_view key) const;
  void check_motion(const syntax::Motion& motion);
  void check_call(const CallView& call);
  void report_unknown_descriptor(const CallView& call);
  /// The call's first argument, which must be a parameter of the action; null if it is not.
  const Binding* check_call_object(const descriptor::DescriptorInfo& d, const CallArg& object);
  void report_missing_arguments(const descriptor::DescriptorInfo& d, const CallView& call,
                                const Binding* object);
  void check_number_argument(const descriptor::DescriptorInfo& d, const CallArg& number);
  /// `(reachable ?c top)` as a condition: checked like the same call in :motion.
  void check_geometric_precondition(const syntax::Formula& f);
  /// Types of action parameter `index` for the attribute check: declared ones, plus those
  /// inferred from unary type predicates of the precondition (`(sponge ?s)`); nullopt when
  /// nothing is known (the check is deferred to --world).
  std::optional<TypeSet> parameter_types_for_attributes(int index) const;
  void infer_parameter_types(const syntax::Formula* precondition);
  /// Every attribute a value of one of `types` has (declared for it or a supertype).
  std::vector<const AttributeInfo*> attributes_available(const TypeSet& types) const;
  void check_attribute_argument(const descriptor::DescriptorInfo& d, const CallArg& object,
                                const Binding* object_binding, const CallArg& attribute);

  // ---- hygiene (hygiene.cpp)
  void check_action_hygiene(const syntax::Action& a);
  void check_unused_declarations();

  // ---- problem (problem.cpp)
  void check_init_fact(const syntax::Formula& f);

  const source::SourceManager& sm_;
  const DomainModel& t_;
  const syntax::Domain& d_;
  diag::DiagnosticEngine& diags_;
  CheckOptions options_;
  Requirements requirements_;
  Suggester suggest_;
  std::vector<std::string_view> object_names_;  // did-you-mean candidates, built once

  std::vector<Binding> scope_;
  ActionContext action_;
  std::vector<std::vector<TypeId>> inferred_;  // per action parameter (capacity reused)
  // Scratch for conjunction walks, kept to reuse their capacity from action to action.
  std::vector<const syntax::Formula*> formula_stack_, positive_, negative_;
  std::vector<CallArg> call_args_;   // the arguments of the call being checked (a CallView's)
  std::vector<TypeSet> list_types_;  // push_variables' resolved list, capacity reused
  // The registry by lower-case name: looking a call up is then one hash, not eight
  // case-insensitive compares.
  std::unordered_map<std::string_view, const descriptor::DescriptorInfo*> descriptors_;
  const syntax::DerivedDecl* derived_ = nullptr;
  const syntax::Problem* problem_ = nullptr;
  std::unordered_map<std::string_view, TypeSet> objects_;  // problem objects

  std::vector<char> predicate_used_;
  std::vector<char> attribute_used_;
  // First use of each feature whose requirement is missing, in the order met.
  std::array<SourceRange, static_cast<std::size_t>(Feature::kCount)> missing_{};
  std::vector<Feature> missing_order_;
};

}  // namespace mdesc::sema
