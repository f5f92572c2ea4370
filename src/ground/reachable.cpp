// Relaxed reachability as Datalog, Fast Downward's translator style: every action becomes a
// rule `action(params) :- positive atoms of a disjunct of its precondition`, every add effect
// a rule `atom :- action(params), positive atoms of its condition`, every derived predicate a
// rule of its body. Negative conditions on fluents are dropped (the relaxation); conditions on
// static predicates, equality and geometric gates filter exactly. The fixpoint is semi-naive:
// each newly reached atom is joined only with atoms reached before it.
#include "reachable.hpp"

#include <algorithm>
#include <stdexcept>

#include "join.hpp"
#include "mdesc/ground/limits.hpp"
#include "plan.hpp"
#include "tables.hpp"

namespace mdesc::ground {
namespace {

/// A signed condition node: the node, or its negation.
struct Signed {
  NodeRef node = kNoNode;
  bool negated = false;
};

/// One disjunct of a condition in negation normal form: literals, existential variables
/// lifted to rule variables, and subformulas the rule cannot join on (universal quantifiers,
/// disjunctions too large to split).
struct Conjunct {
  std::vector<Signed> literals;
  std::vector<std::uint32_t> lifted;
  std::vector<Signed> opaque;
};

/// Splitting disjunctions multiplies rules; beyond this a subformula stays opaque.
constexpr std::size_t kMaxDisjuncts = 256;

class DnfBuilder {
 public:
  explicit DnfBuilder(const Task& task) : task_(task) {}

  std::vector<Conjunct> of(NodeRef ref, bool negated) {
    if (ref == kNoNode) return {Conjunct{}};
    const CondNode& n = task_.nodes[ref];
    switch (n.kind) {
      case CondKind::kTrue:
        return negated ? std::vector<Conjunct>{} : std::vector{Conjunct{}};
      case CondKind::kFalse:
        return negated ? std::vector{Conjunct{}} : std::vector<Conjunct>{};
      case CondKind::kAtom:
      case CondKind::kEquals:
      case CondKind::kGeometric:
        return {Conjunct{{{ref, negated}}, {}, {}}};
      case CondKind::kNot:
        return of(task_.children[n.first_child], !negated);
      case CondKind::kAnd:
      case CondKind::kOr: {
        const bool conjunction = (n.kind == CondKind::kAnd) != negated;
        std::vector<Conjunct> out;
        if (conjunction) {
          out.push_back({});
          for (auto c : task_.children_of(n)) {
            auto part = of(c, negated);
            if (out.size() * part.size() > kMaxDisjuncts)
              return {Conjunct{{}, {}, {{ref, negated}}}};
            out = product(out, part);
          }
        } else {
          for (auto c : task_.children_of(n)) {
            auto part = of(c, negated);
            out.insert(out.end(), part.begin(), part.end());
            if (out.size() > kMaxDisjuncts) return {Conjunct{{}, {}, {{ref, negated}}}};
          }
        }
        return out;
      }
      case CondKind::kExists:
      case CondKind::kForall: {
        const bool existential = (n.kind == CondKind::kExists) != negated;
        if (!existential) return {Conjunct{{}, {}, {{ref, negated}}}};
        auto body = of(task_.children[n.first_child], negated);
        for (auto& c : body)
          for (auto slot : task_.vars_of(n)) c.lifted.push_back(slot);
        return body;
      }
    }
    return {};
  }

  static std::vector<Conjunct> product(const std::vector<Conjunct>& a,
                                       const std::vector<Conjunct>& b) {
    std::vector<Conjunct> out;
    for (const auto& x : a)
      for (const auto& y : b) {
        Conjunct c = x;
        c.literals.insert(c.literals.end(), y.literals.begin(), y.literals.end());
        c.lifted.insert(c.lifted.end(), y.lifted.begin(), y.lifted.end());
        c.opaque.insert(c.opaque.end(), y.opaque.begin(), y.opaque.end());
        out.push_back(std::move(c));
      }
    return out;
  }

 private:
  const Task& task_;
};

bool mentions_only_static(const Task& task, NodeRef ref) {
  const CondNode& n = task.nodes[ref];
  if (n.kind == CondKind::kAtom) return !task.predicates[n.pred].fluent;
  for (auto c : task.children_of(n))
    if (!mentions_only_static(task, c)) return false;
  return true;
}

struct Rule {
  std::uint32_t head = 0;  // atom tag
  std::vector<Term> head_terms;
  JoinPlan join;
  std::vector<Signed> filters;  // prune the join
  std::vector<Signed> checks;   // actions only: must hold for the action to be reported
};

/// One effect literal of a schema with the conditions and forall variables above it.
struct EffectInstance {
  NodeRef effect = kNoNode;
  std::vector<NodeRef> conditions;
  std::vector<std::uint32_t> forall_slots;
};

void collect_instances(const Task& task, NodeRef ref, EffectInstance context,
                       std::vector<EffectInstance>& out) {
  if (ref == kNoNode) return;
  const EffNode& n = task.effects[ref];
  switch (n.kind) {
    case EffKind::kNone:
      return;
    case EffKind::kAdd:
    case EffKind::kDelete:
      context.effect = ref;
      out.push_back(std::move(context));
      return;
    case EffKind::kAnd:
      for (auto c : task.children_of(n)) collect_instances(task, c, context, out);
      return;
    case EffKind::kWhen:
      context.conditions.push_back(n.cond);
      collect_instances(task, task.children[n.first_child], std::move(context), out);
      return;
    case EffKind::kForall:
      for (auto slot : task.vars_of(n)) context.forall_slots.push_back(slot);
      collect_instances(task, task.children[n.first_child], std::move(context), out);
      return;
  }
}

std::uint64_t mask_of(const std::vector<std::uint32_t>& slots) {
  std::uint64_t m = 0;
  for (auto s : slots) m |= std::uint64_t{1} << s;
  return m;
}

class Explorer {
 public:
  Explorer(const Task& task, Geometry geometry, bool require_effect, std::uint64_t budget)
      : task_(task), geometry_(geometry), require_effect_(require_effect), budget_{0, budget} {
    action_tag_ = static_cast<std::uint32_t>(task.predicates.size());
    for (SchemaId s = 0; s < task.schemas.size(); ++s) compile_schema(s);
    for (const auto& r : task.derived) compile_derived(r);
    prepare_index();
  }

  GroundActionList run(std::span<const GroundAtom> start) {
    // The start atoms count as reached at once: report-time checks read static atoms, which
    // must all be visible whatever the queue order.
    for (const auto& f : start) {
      const AtomId a = atoms_.insert(f.pred, f.args).first;
      push(a);
      reached_.set(a);
    }
    binding_.assign(max_slots_ + 1, 0);
    for (std::uint32_t r = 0; r < rules_.size(); ++r)
      if (rules_[r].join.literals.empty()) fire(r, -1, 0);
    for (std::size_t head = 0; head < queue_.size(); ++head) {
      const AtomId a = queue_[head];
      const std::uint32_t tag = atoms_.tag(a);
      index_.add(a, tag, atoms_.values(a));
      reached_.set(a);
      if (tag >= action_tag_) emit_direct_adds(tag - action_tag_, a);
      for (const auto& [rule, literal] : triggers_[tag]) fire(rule, static_cast<int>(literal), a);
    }
    return collect();
  }

 private:
  void push(AtomId a) {
    if (queued_.set(a)) queue_.push_back(a);
  }

  void add_rule(Rule rule) {
    const auto id = static_cast<std::uint32_t>(rules_.size());
    for (std::uint32_t l = 0; l < rule.join.literals.size(); ++l)
      trigger_list(rule.join.literals[l].pred).push_back({id, l});
    max_slots_ = std::max<std::size_t>(max_slots_, rule.join.slot_count);
    rules_.push_back(std::move(rule));
  }

  std::vector<std::pair<std::uint32_t, std::uint32_t>>& trigger_list(std::uint32_t tag) {
    if (tag >= triggers_.size()) triggers_.resize(tag + 1);
    return triggers_[tag];
  }

  /// Turns a conjunct into a rule body. Positive atoms join; equalities and geometric gates
  /// filter the join. Negated static atoms, inequalities and static universal conditions do
  /// not prune the fixpoint (Fast Downward drops every negative condition from its Datalog
  /// program); for actions they are checked when the action is reported, as Fast Downward's
  /// instantiation does. Negated fluent atoms are relaxed away.
  void body(const Conjunct& c, Rule& rule, bool action) {
    for (const Signed& s : c.literals) {
      const CondNode& n = task_.nodes[s.node];
      if (n.kind == CondKind::kAtom && !s.negated) {
        auto terms = task_.terms_of(n);
        rule.join.literals.push_back({n.pred, {terms.begin(), terms.end()}});
      } else if (n.kind == CondKind::kGeometric || (n.kind == CondKind::kEquals && !s.negated)) {
        rule.filters.push_back(s);
      } else if (action && (n.kind == CondKind::kEquals || !task_.predicates[n.pred].fluent)) {
        rule.checks.push_back(s);
      }
    }
    if (action)
      for (const Signed& s : c.opaque)
        if (mentions_only_static(task_, s.node)) rule.checks.push_back(s);
    for (std::uint32_t f = 0; f < rule.filters.size(); ++f)
      rule.join.filters.push_back({free_slots(task_, rule.filters[f].node), f});
  }

  bool fits_join(const Rule& rule) const {
    return rule.join.literals.size() <= 63 && rule.join.filters.size() <= 63;
  }

  void compile_schema(SchemaId s) {
    const Schema& schema = task_.schemas[s];
    max_slots_ = std::max(max_slots_, schema.vars.size());
    std::vector<std::uint32_t> params(schema.param_count);
    for (std::uint32_t k = 0; k < schema.param_count; ++k) params[k] = k;
    auto domains = slot_domains(task_, schema.vars);
    DnfBuilder dnf(task_);
    for (const Conjunct& c : dnf.of(schema.precondition, false)) {
      Rule rule;
      rule.head = action_tag_ + s;
      for (auto k : params) rule.head_terms.push_back({k, true});
      rule.join.slot_count = static_cast<std::uint32_t>(schema.vars.size());
      rule.join.domains = domains;
      rule.join.required = mask_of(params) | mask_of(c.lifted);
      body(c, rule, true);
      if (fits_join(rule)) add_rule(std::move(rule));
    }
    // Effects: unconditional adds are emitted with the action; the rest become rules.
    std::vector<EffectInstance> instances;
    collect_instances(task_, schema.effect, {}, instances);
    direct_adds_.emplace_back();
    always_effective_.push_back(false);
    effect_instances_.push_back(instances);
    for (const auto& inst : instances) {
      const EffNode& e = task_.effects[inst.effect];
      if (e.kind != EffKind::kAdd) continue;
      if (inst.conditions.empty() && inst.forall_slots.empty()) {
        direct_adds_.back().push_back(inst.effect);
        always_effective_.back() = true;
        continue;
      }
      std::vector<Conjunct> conds{Conjunct{}};
      for (NodeRef c : inst.conditions) conds = DnfBuilder::product(conds, dnf.of(c, false));
      for (const Conjunct& c : conds) {
        Rule rule;
        rule.head = e.pred;
        auto terms = task_.terms_of(e);
        rule.head_terms.assign(terms.begin(), terms.end());
        rule.join.slot_count = static_cast<std::uint32_t>(schema.vars.size());
        rule.join.domains = domains;
        rule.join.required = mask_of(params) | mask_of(inst.forall_slots) | mask_of(c.lifted);
        std::vector<Term> action_terms;
        for (auto k : params) action_terms.push_back({k, true});
        rule.join.literals.push_back({action_tag_ + s, action_terms});
        body(c, rule, false);
        if (fits_join(rule)) add_rule(std::move(rule));
      }
    }
  }

  void compile_derived(const DerivedRule& r) {
    DnfBuilder dnf(task_);
    const std::uint32_t arity = task_.predicates[r.head].arity;
    for (const Conjunct& c : dnf.of(r.body, false)) {
      Rule rule;
      rule.head = r.head;
      for (std::uint32_t k = 0; k < arity; ++k) rule.head_terms.push_back({k, true});
      rule.join.slot_count = static_cast<std::uint32_t>(r.vars.size());
      rule.join.domains = slot_domains(task_, r.vars);
      std::vector<std::uint32_t> head_slots(arity);
      for (std::uint32_t k = 0; k < arity; ++k) head_slots[k] = k;
      rule.join.required = mask_of(head_slots) | mask_of(c.lifted);
      body(c, rule, false);
      if (fits_join(rule)) add_rule(std::move(rule));
    }
  }

  /// Per-position lists only for tags some rule joins on besides triggering.
  void prepare_index() {
    const std::size_t tags = action_tag_ + task_.schemas.size();
    triggers_.resize(std::max(triggers_.size(), tags));
    std::vector<std::uint32_t> arity(tags);
    std::vector<std::uint8_t> indexed(tags, 0);
    for (PredId p = 0; p < task_.predicates.size(); ++p) arity[p] = task_.predicates[p].arity;
    for (SchemaId s = 0; s < task_.schemas.size(); ++s)
      arity[action_tag_ + s] = task_.schemas[s].param_count;
    for (const Rule& r : rules_)
      if (r.join.literals.size() > 1)
        for (const auto& l : r.join.literals) indexed[l.pred] = 1;
    index_.reset(arity, indexed, static_cast<std::uint32_t>(task_.object_names.size()), false);
  }

  Evaluator evaluator() const {
    return Evaluator(task_, atoms_, reached_, geometry_, budget_.limit ? &budget_ : nullptr);
  }

  void fire(std::uint32_t r, int trigger, AtomId atom) {
    try {
      fire_rule(r, trigger, atom);
    } catch (const WorkBudgetSpent&) {
      // The whole fixpoint shares one budget; the rule that spent it names its action.
      const std::uint32_t head = rules_[r].head;
      if (head >= action_tag_)
        throw GroundingLimitExceeded(task_, head - action_tag_, budget_.limit);
      if (task_.schemas.empty())
        throw std::length_error("the derived predicates take too many steps");
      throw GroundingLimitExceeded(task_, current_schema_, budget_.limit);
    }
  }

  void fire_rule(std::uint32_t r, int trigger, AtomId atom) {
    const Rule& rule = rules_[r];
    const Evaluator eval = evaluator();
    auto filter = [&](std::uint32_t id, std::uint32_t* b) {
      if (budget_.limit && !budget_.spend()) throw WorkBudgetSpent{};
      return eval.holds(rule.filters[id].node, b) != rule.filters[id].negated;
    };
    auto emit = [&](std::uint32_t* b) {
      if (budget_.limit && !budget_.spend()) throw WorkBudgetSpent{};
      scratch_.clear();
      for (const Term& t : rule.head_terms) scratch_.push_back(t.is_var ? b[t.value] : t.value);
      const AtomId a = atoms_.insert(rule.head, scratch_).first;
      push(a);
      if (rule.head >= action_tag_ && !valid_.test(a)) {
        bool ok = true;
        for (const Signed& c : rule.checks) ok = ok && eval.holds(c.node, b) != c.negated;
        if (ok) valid_.set(a);
      }
    };
    Join<decltype(filter), decltype(emit)> join(rule.join, index_, atoms_, filter, emit);
    if (trigger < 0)
      join.run(binding_.data());
    else
      join.run_triggered(binding_.data(), static_cast<std::uint32_t>(trigger), atom);
  }

  void emit_direct_adds(SchemaId s, AtomId action) {
    if (direct_adds_[s].empty()) return;
    // Copied: interning the added atoms may move the table's storage.
    const auto view = atoms_.values(action);
    std::vector<std::uint32_t> args(view.begin(), view.end());
    for (NodeRef e : direct_adds_[s]) {
      const EffNode& n = task_.effects[e];
      scratch_.clear();
      for (const Term& t : task_.terms_of(n))
        scratch_.push_back(t.is_var ? args[t.value] : t.value);
      push(atoms_.insert(n.pred, scratch_).first);
    }
  }

  /// Whether an instance of an effect can take place for the action bound in `b`.
  bool effective(const EffectInstance& inst, std::uint32_t k, std::uint32_t* b,
                 const Evaluator& eval) {
    if (k < inst.forall_slots.size()) {
      const std::uint32_t slot = inst.forall_slots[k];
      const std::uint32_t domain = slot_domain(b, slot);
      for (ObjectId o : task_.domains[domain].objects) {
        b[slot] = o;
        if (effective(inst, k + 1, b, eval)) return true;
      }
      return false;
    }
    for (NodeRef c : inst.conditions)
      if (!eval.possible(c, b, false)) return false;
    const EffNode& n = task_.effects[inst.effect];
    if (n.kind == EffKind::kAdd) return true;
    scratch_.clear();
    for (const Term& t : task_.terms_of(n)) scratch_.push_back(t.is_var ? b[t.value] : t.value);
    auto a = atoms_.find(n.pred, scratch_);
    return a && reached_.test(*a);
  }

  std::uint32_t slot_domain(const std::uint32_t*, std::uint32_t slot) const {
    return task_.schemas[current_schema_].vars[slot].domain;
  }

  GroundActionList collect() {
    GroundActionList out;
    // Unbudgeted: the fixpoint is done, and checking what it found is linear in it.
    const Evaluator eval(task_, atoms_, reached_, geometry_);
    for (AtomId a = 0; a < atoms_.size(); ++a) {
      const std::uint32_t tag = atoms_.tag(a);
      if (tag < action_tag_) continue;
      const SchemaId s = tag - action_tag_;
      const auto args = atoms_.values(a);
      bool keep = valid_.test(a) && (always_effective_[s] || !require_effect_);
      if (!keep && valid_.test(a)) {
        current_schema_ = s;
        std::copy(args.begin(), args.end(), binding_.begin());
        for (const auto& inst : effect_instances_[s])
          if ((keep = effective(inst, 0, binding_.data(), eval))) break;
      }
      if (keep) out.push(s, args);
    }
    out.sort(task_);
    return out;
  }

  const Task& task_;
  Geometry geometry_;
  std::uint32_t action_tag_ = 0;
  std::vector<Rule> rules_;
  std::vector<std::vector<std::pair<std::uint32_t, std::uint32_t>>> triggers_;
  std::vector<std::vector<NodeRef>> direct_adds_;
  std::vector<bool> always_effective_;
  std::vector<std::vector<EffectInstance>> effect_instances_;
  TupleTable atoms_;
  AtomSet queued_, reached_;
  AtomSet valid_;  // action atoms whose report-time checks passed for some rule
  FactIndex index_;
  std::vector<AtomId> queue_;
  std::vector<std::uint32_t> binding_;
  std::vector<std::uint32_t> scratch_;
  std::size_t max_slots_ = 1;
  SchemaId current_schema_ = 0;
  bool require_effect_ = true;
  mutable WorkBudget budget_;
};

}  // namespace

GroundActionList relaxed_reachable(const Task& task, std::span<const GroundAtom> start,
                                   Geometry geometry, bool require_effect, std::uint64_t budget) {
  Explorer explorer(task, geometry, require_effect, budget);
  return explorer.run(start);
}

}  // namespace mdesc::ground
