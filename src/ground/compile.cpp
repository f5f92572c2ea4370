// Domain + world -> Task: interned objects, predicates and type domains, and the formulas of
// every action and derived rule as flat node pools.
#include <fmt/format.h>

#include <algorithm>
#include <map>

#include "mdesc/ground/task.hpp"

namespace mdesc::ground {

std::optional<ObjectId> Task::find_object(std::string_view name) const {
  auto it = object_index.find(world::lower(name));
  if (it == object_index.end()) return std::nullopt;
  return it->second;
}

std::optional<SchemaId> Task::find_schema(std::string_view name) const {
  auto it = schema_index.find(world::lower(name));
  if (it == schema_index.end()) return std::nullopt;
  return it->second;
}

std::optional<AttributeId> Task::find_attribute(std::string_view name) const {
  const std::string key = world::lower(name);
  for (AttributeId a = 0; a < attribute_names.size(); ++a)
    if (attribute_names[a] == key) return a;
  return std::nullopt;
}

std::string Task::spell(PredId pred, std::span<const ObjectId> args) const {
  std::string s = "(" + predicates[pred].name;
  for (ObjectId o : args) s += " " + object_names[o];
  return s + ")";
}

namespace {

using diag::DiagId;
using syntax::FormulaKind;

/// Why a condition of a kind the grounder cannot evaluate is refused: numeric comparisons,
/// timed conditions, preferences.
std::string unsupported_condition(const syntax::Formula& f) {
  switch (f.kind) {
    case FormulaKind::kCompare:
      return fmt::format(
          "numeric fluents: the comparison ({} ...) cannot be grounded; mdesc ground evaluates "
          "propositional conditions only",
          f.head.text());
    case FormulaKind::kTimed:
      return fmt::format(
          "durative actions: ({} ...) is a timed condition; mdesc ground grounds instantaneous "
          "actions only",
          f.head.text());
    default:
      return "preferences (PDDL3) cannot be grounded; mdesc ground evaluates hard conditions "
             "only";
  }
}

class Compiler {
 public:
  Compiler(const world::DomainSymbols& symbols, const world::World& world,
           diag::DiagnosticEngine& diags)
      : symbols_(symbols), world_(world), diags_(diags) {}

  std::optional<Task> run() {
    objects();
    predicates();
    attributes();
    init();
    const auto& domain = symbols_.domain();
    for (std::size_t k = 0; k < domain.actions.size(); ++k) schema(domain.actions[k], k);
    for (const auto& d : domain.derived) derived(d);
    if (failed_) return std::nullopt;
    stratify();
    if (failed_) return std::nullopt;
    order_schemas();
    if (world_.reachability) task_.reachability = world_.reachability->sphere;
    return std::move(task_);
  }

 private:
  /// Slots of the schema or rule being compiled, and the names in scope.
  struct Scope {
    std::vector<Variable>* vars = nullptr;
    std::vector<std::pair<std::string, std::uint32_t>> names;  // innermost last
    std::vector<PredId>* reads = nullptr;
    bool* has_geometry = nullptr;
    std::optional<std::uint32_t> find(std::string_view key) const {
      for (auto it = names.rbegin(); it != names.rend(); ++it)
        if (it->first == key) return it->second;
      return std::nullopt;
    }
  };

  void error(DiagId id, source::SourceRange range, std::string message) {
    diags_.report(id, range, std::move(message));
    failed_ = true;
  }

  std::uint32_t domain_of(world::TypeUnion types) {
    std::sort(types.begin(), types.end());
    types.erase(std::unique(types.begin(), types.end()), types.end());
    auto it = domain_index_.find(types);
    if (it != domain_index_.end()) return it->second;
    ObjectDomain d;
    d.types = types;
    d.member.assign(task_.object_names.size(), false);
    for (ObjectId o = 0; o < task_.object_names.size(); ++o)
      if (symbols_.fits(object_types_[o], types)) {
        d.objects.push_back(o);
        d.member[o] = true;
      }
    const auto id = static_cast<std::uint32_t>(task_.domains.size());
    task_.domains.push_back(std::move(d));
    domain_index_.emplace(std::move(types), id);
    return id;
  }

  void add_object(const std::string& name, world::TypeUnion types) {
    const std::string key = world::lower(name);
    if (task_.object_index.count(key)) return;  // duplicate: validation reports it
    task_.object_index.emplace(key, static_cast<ObjectId>(task_.object_names.size()));
    task_.object_names.push_back(name);
    object_types_.push_back(std::move(types));
  }

  void objects() {
    for (const auto& c : symbols_.constants()) add_object(c.name, c.types);
    for (const auto& o : world_.objects) {
      world::TypeUnion types;
      for (const auto& t : o.types)
        if (auto id = symbols_.find_type(t)) types.push_back(*id);
      if (types.empty()) types.push_back(world::kObjectType);
      add_object(o.name, types);
    }
    std::vector<ObjectId> order(task_.object_names.size());
    for (ObjectId o = 0; o < order.size(); ++o) order[o] = o;
    std::stable_sort(order.begin(), order.end(), [&](ObjectId a, ObjectId b) {
      return task_.object_names[a] < task_.object_names[b];
    });
    task_.object_rank.resize(order.size());
    for (std::uint32_t r = 0; r < order.size(); ++r) task_.object_rank[order[r]] = r;
    task_.is_manipulator.assign(task_.object_names.size(), false);
    if (auto t = symbols_.find_type("manipulator"))
      for (ObjectId o = 0; o < task_.object_names.size(); ++o)
        task_.is_manipulator[o] = symbols_.fits(object_types_[o], {*t});
    if (world_.manipulator)
      if (auto o = task_.find_object(world_.manipulator->name)) task_.is_manipulator[*o] = true;
  }

  void predicates() {
    for (const auto& p : symbols_.predicates()) {
      task_.predicate_index.emplace(world::lower(p.name),
                                    static_cast<PredId>(task_.predicates.size()));
      task_.predicates.push_back(
          {p.name, static_cast<std::uint32_t>(p.params.size()), p.fluent, p.derived});
    }
  }

  void attributes() {
    for (const auto& a : symbols_.attributes())
      task_.attribute_names.push_back(world::lower(a.name));
    const std::size_t n = task_.attribute_names.size();
    task_.attributes.assign(task_.object_names.size() * n, std::nullopt);
    for (const auto& o : world_.objects) {
      auto id = task_.find_object(o.name);
      if (!id) continue;
      for (const auto& a : o.attributes)
        if (auto attr = task_.find_attribute(a.name)) task_.attributes[*id * n + *attr] = a.value;
    }
  }

  void init() {
    for (const auto& f : world_.init) {
      auto it = task_.predicate_index.find(world::lower(f.predicate));
      if (it == task_.predicate_index.end()) continue;  // validation reports it
      if (task_.predicates[it->second].arity != f.args.size()) continue;
      GroundAtom atom{it->second, {}};
      bool ok = true;
      for (const auto& a : f.args) {
        auto o = task_.find_object(a);
        ok = ok && o.has_value();
        if (o) atom.args.push_back(*o);
      }
      if (ok) task_.init.push_back(std::move(atom));
    }
  }

  void add_slots(const std::vector<Variable>& vars, const std::vector<std::uint32_t>& slots) {
    for (auto slot : slots) {
      task_.var_slots.push_back(slot);
      task_.var_domains.push_back(vars[slot].domain);
    }
  }

  std::uint32_t new_var(Scope& scope, const syntax::TypedName& t) {
    const auto slot = static_cast<std::uint32_t>(scope.vars->size());
    scope.vars->push_back(
        {std::string(t.name.text()), symbols_.resolve(t), domain_of(symbols_.resolve(t))});
    scope.names.emplace_back(t.name.key(), slot);
    return slot;
  }

  bool term(const syntax::Term& t, const Scope& scope, Term& out) {
    switch (t.kind) {
      case syntax::Term::Kind::kVariable:
        if (auto slot = scope.find(t.name.key())) {
          out = {*slot, true};
          return true;
        }
        error(DiagId::GroundUnresolved, t.range,
              fmt::format("'{}' is not a parameter or quantified variable here", t.name.text()));
        return false;
      case syntax::Term::Kind::kName:
        if (!symbols_.find_constant(t.name.key())) {
          error(DiagId::GroundUnresolved, t.range,
                fmt::format("'{}' is not a constant of the domain; a domain can name only its "
                            ":constants, not the objects of a problem",
                            t.name.text()));
          return false;
        }
        if (auto o = task_.find_object(t.name.text())) {
          out = {*o, false};
          return true;
        }
        error(DiagId::GroundUnresolved, t.range,
              fmt::format("'{}' is neither a constant of the domain nor an object of the world",
                          t.name.text()));
        return false;
      case syntax::Term::Kind::kNumber:
      case syntax::Term::Kind::kFunction:
        error(DiagId::UnsupportedConstruct, t.range,
              "numeric fluents: mdesc ground does not evaluate numeric terms");
        return false;
      case syntax::Term::Kind::kNested:
        error(DiagId::GroundUnresolved, t.range, "a nested term cannot be grounded");
        return false;
    }
    return false;
  }

  bool terms(syntax::Seq<syntax::Term> args, const Scope& scope, std::uint32_t& first,
             std::uint32_t& count) {
    std::vector<Term> out;
    for (const auto& a : args) {
      Term t;
      if (!term(a, scope, t)) return false;
      out.push_back(t);
    }
    first = static_cast<std::uint32_t>(task_.terms.size());
    count = static_cast<std::uint32_t>(out.size());
    task_.terms.insert(task_.terms.end(), out.begin(), out.end());
    return true;
  }

  NodeRef push(CondNode n) {
    task_.nodes.push_back(n);
    return static_cast<NodeRef>(task_.nodes.size() - 1);
  }

  /// Pushes `n` (a CondNode or an EffNode) with `kids` as its children.
  template <class Node>
  NodeRef with_children(Node n, const std::vector<NodeRef>& kids) {
    n.first_child = static_cast<std::uint32_t>(task_.children.size());
    n.child_count = static_cast<std::uint32_t>(kids.size());
    task_.children.insert(task_.children.end(), kids.begin(), kids.end());
    return push(n);
  }

  /// A quantifier's variables, in scope for its one child, compiled by `body` (as a condition
  /// or as an effect); `n` gets their slots. kNoNode when the body does not compile.
  template <class Node, class Body>
  NodeRef quantified(const syntax::Formula& f, Scope& scope, Node& n, Body body) {
    const std::size_t names_before = scope.names.size();
    std::vector<std::uint32_t> slots;
    for (const auto& v : f.vars) slots.push_back(new_var(scope, v));
    const NodeRef child = body(*f.children[0]);
    scope.names.resize(names_before);
    if (child == kNoNode) return kNoNode;
    n.first_var = static_cast<std::uint32_t>(task_.var_slots.size());
    n.var_count = static_cast<std::uint32_t>(slots.size());
    add_slots(*scope.vars, slots);
    return child;
  }

  NodeRef cond(const syntax::Formula& f, Scope& scope) {
    CondNode n;
    n.range = f.range;
    switch (f.kind) {
      case FormulaKind::kEmpty:
        n.kind = CondKind::kTrue;
        return push(n);
      case FormulaKind::kAtom:
        return atom(f, scope);
      case FormulaKind::kEquals:
        if (f.args.size() != 2) {
          error(DiagId::GroundUnresolved, f.range, "'=' compares exactly two terms");
          return kNoNode;
        }
        n.kind = CondKind::kEquals;
        if (!terms(f.args, scope, n.first_term, n.term_count)) return kNoNode;
        return push(n);
      case FormulaKind::kNot:
      case FormulaKind::kAnd:
      case FormulaKind::kOr: {
        n.kind = f.kind == FormulaKind::kNot   ? CondKind::kNot
                 : f.kind == FormulaKind::kAnd ? CondKind::kAnd
                                               : CondKind::kOr;
        std::vector<NodeRef> kids;
        for (const auto& c : f.children) {
          const NodeRef k = cond(*c, scope);
          if (k == kNoNode) return kNoNode;
          kids.push_back(k);
        }
        if (n.kind == CondKind::kNot && kids.size() != 1) {
          error(DiagId::GroundUnresolved, f.range, "'not' takes exactly one formula");
          return kNoNode;
        }
        return with_children(n, kids);
      }
      case FormulaKind::kImply: {
        if (f.children.size() != 2) {
          error(DiagId::GroundUnresolved, f.range, "'imply' takes exactly two formulas");
          return kNoNode;
        }
        const NodeRef a = cond(*f.children[0], scope);
        const NodeRef b = cond(*f.children[1], scope);
        if (a == kNoNode || b == kNoNode) return kNoNode;
        CondNode neg;
        neg.kind = CondKind::kNot;
        neg.range = f.children[0]->range;
        const NodeRef not_a = with_children(neg, {a});
        n.kind = CondKind::kOr;
        return with_children(n, {not_a, b});
      }
      case FormulaKind::kExists:
      case FormulaKind::kForall: {
        n.kind = f.kind == FormulaKind::kExists ? CondKind::kExists : CondKind::kForall;
        if (f.children.size() != 1) {
          error(DiagId::GroundUnresolved, f.range, "a quantifier takes one formula");
          return kNoNode;
        }
        const NodeRef body =
            quantified(f, scope, n, [&](const syntax::Formula& g) { return cond(g, scope); });
        if (body == kNoNode) return kNoNode;
        return with_children(n, {body});
      }
      case FormulaKind::kCompare:
      case FormulaKind::kTimed:
      case FormulaKind::kPreference:
        error(DiagId::UnsupportedConstruct, f.range, unsupported_condition(f));
        return kNoNode;
      case FormulaKind::kWhen:
      case FormulaKind::kAssign:
        error(DiagId::GroundUnresolved, f.range,
              fmt::format("'{}' is an effect and cannot stand in a condition", f.head.text()));
        return kNoNode;
    }
    return kNoNode;
  }

  NodeRef atom(const syntax::Formula& f, Scope& scope) {
    CondNode n;
    n.range = f.range;
    auto it = task_.predicate_index.find(std::string(f.head.key()));
    if (it == task_.predicate_index.end()) {
      // A geometric gate: (reachable ?c top).
      const auto* d = descriptor::find_descriptor(f.head.key());
      if (d && d->is_gate && f.args.size() == 2 && f.args[1].kind == syntax::Term::Kind::kName) {
        auto attr = task_.find_attribute(f.args[1].name.text());
        if (!attr) {
          error(DiagId::GroundUnresolved, f.args[1].range,
                fmt::format("the domain declares no attribute '{}'", f.args[1].name.text()));
          return kNoNode;
        }
        Term t;
        if (!term(f.args[0], scope, t)) return kNoNode;
        n.kind = CondKind::kGeometric;
        n.descriptor = d->id;
        n.attribute = *attr;
        n.first_term = static_cast<std::uint32_t>(task_.terms.size());
        n.term_count = 1;
        task_.terms.push_back(t);
        if (scope.has_geometry) *scope.has_geometry = true;
        return push(n);
      }
      error(DiagId::GroundUnresolved, f.head.range,
            fmt::format("the domain declares no predicate '{}'", f.head.text()));
      return kNoNode;
    }
    const Predicate& p = task_.predicates[it->second];
    if (p.arity != f.args.size()) {
      error(DiagId::GroundUnresolved, f.range,
            fmt::format("'{}' takes {} arguments, got {}", p.name, p.arity, f.args.size()));
      return kNoNode;
    }
    n.kind = CondKind::kAtom;
    n.pred = it->second;
    if (!terms(f.args, scope, n.first_term, n.term_count)) return kNoNode;
    if (scope.reads) scope.reads->push_back(n.pred);
    return push(n);
  }

  NodeRef push(EffNode n) {
    task_.effects.push_back(n);
    return static_cast<NodeRef>(task_.effects.size() - 1);
  }

  NodeRef effect(const syntax::Formula& f, Scope& scope) {
    EffNode n;
    n.range = f.range;
    switch (f.kind) {
      case FormulaKind::kEmpty:
        return push(n);
      case FormulaKind::kAtom:
      case FormulaKind::kNot: {
        const syntax::Formula* a = &f;
        if (f.kind == FormulaKind::kNot) {
          if (f.children.size() != 1 || f.children[0]->kind != FormulaKind::kAtom) {
            error(DiagId::GroundUnresolved, f.range, "an effect can only negate an atom");
            return kNoNode;
          }
          a = f.children[0];
        }
        auto it = task_.predicate_index.find(std::string(a->head.key()));
        if (it == task_.predicate_index.end() ||
            task_.predicates[it->second].arity != a->args.size()) {
          error(DiagId::GroundUnresolved, a->range,
                fmt::format("'{}' is no predicate of this arity", a->head.text()));
          return kNoNode;
        }
        if (task_.predicates[it->second].derived) {
          error(DiagId::GroundUnresolved, a->range,
                fmt::format("'{}' is derived; effects cannot change it", a->head.text()));
          return kNoNode;
        }
        n.kind = f.kind == FormulaKind::kNot ? EffKind::kDelete : EffKind::kAdd;
        n.pred = it->second;
        if (!terms(a->args, scope, n.first_term, n.term_count)) return kNoNode;
        return push(n);
      }
      case FormulaKind::kAnd: {
        n.kind = EffKind::kAnd;
        std::vector<NodeRef> kids;
        for (const auto& c : f.children) {
          const NodeRef k = effect(*c, scope);
          if (k == kNoNode) return kNoNode;
          kids.push_back(k);
        }
        return with_children(n, kids);
      }
      case FormulaKind::kWhen: {
        if (f.children.size() != 2) {
          error(DiagId::GroundUnresolved, f.range, "'when' takes a condition and an effect");
          return kNoNode;
        }
        n.kind = EffKind::kWhen;
        std::vector<PredId>* reads = scope.reads;
        scope.reads = &effect_reads_;
        n.cond = cond(*f.children[0], scope);
        scope.reads = reads;
        const NodeRef body = effect(*f.children[1], scope);
        if (n.cond == kNoNode || body == kNoNode) return kNoNode;
        return with_children(n, {body});
      }
      case FormulaKind::kForall: {
        if (f.children.size() != 1) {
          error(DiagId::GroundUnresolved, f.range, "'forall' takes one effect");
          return kNoNode;
        }
        n.kind = EffKind::kForall;
        const NodeRef body =
            quantified(f, scope, n, [&](const syntax::Formula& g) { return effect(g, scope); });
        if (body == kNoNode) return kNoNode;
        return with_children(n, {body});
      }
      case FormulaKind::kAssign: {
        // Action costs: (increase (total-cost) N) changes no fact; grounding ignores it.
        const bool cost = f.head.key() == "increase" && !f.args.empty() &&
                          f.args[0].kind == syntax::Term::Kind::kFunction &&
                          f.args[0].name.key() == "total-cost";
        if (cost) {
          if (!noted_costs_) {
            task_.remarks.push_back(
                "action costs ((increase (total-cost) ...)) are ignored: they change no fact");
            noted_costs_ = true;
          }
          return push(n);
        }
        error(DiagId::UnsupportedConstruct, f.range,
              fmt::format("numeric fluents: the effect ({} ...) cannot be grounded; mdesc ground "
                          "supports only (increase (total-cost) ...), which it ignores",
                          f.head.text()));
        return kNoNode;
      }
      default:
        error(DiagId::GroundUnresolved, f.range, "this is not an effect");
        return kNoNode;
    }
  }

  void params(syntax::Seq<syntax::TypedName> list, Scope& scope) {
    for (const auto& p : list) new_var(scope, p);
  }

  /// The model's resolved :motion calls of action `action`, as task ids.
  std::vector<MotionCall> motion(std::size_t action) const {
    std::vector<MotionCall> out;
    const sema::DomainModel& model = symbols_.model();
    for (const sema::DescriptorCallInfo& call : model.motion_calls(action)) {
      if (!call.complete) continue;
      auto attribute = task_.find_attribute(call.attribute);
      if (!attribute) continue;
      MotionCall m;
      m.descriptor = call.descriptor->id;
      if (call.object.kind == sema::CallObject::Kind::kParameter) {
        m.object = {call.object.index, true};
      } else {
        auto o = task_.find_object(model.constants()[call.object.index].decl->name.key());
        if (!o) continue;
        m.object = {*o, false};
      }
      m.attribute = *attribute;
      m.weight = call.weight;
      m.number = call.number;
      m.range = call.range;
      out.push_back(m);
    }
    return out;
  }

  void schema(const syntax::Action& a, std::size_t index) {
    if (a.durative) {
      error(DiagId::UnsupportedConstruct, a.name_range.valid() ? a.name_range : a.range,
            fmt::format("durative actions: '{}' is a :durative-action; mdesc ground grounds "
                        "instantaneous actions (:action) only",
                        a.name.text()));
      return;
    }
    Schema s;
    s.name = a.name.text();
    s.range = a.range;
    Scope scope;
    scope.vars = &s.vars;
    scope.reads = &s.reads;
    scope.has_geometry = &s.has_geometry;
    params(a.params, scope);
    s.param_count = static_cast<std::uint32_t>(a.params.size());
    if (a.precondition) s.precondition = cond(*a.precondition, scope);
    if (a.effect) s.effect = effect(*a.effect, scope);
    std::sort(s.reads.begin(), s.reads.end());
    s.reads.erase(std::unique(s.reads.begin(), s.reads.end()), s.reads.end());
    s.motion = motion(index);
    if (s.vars.size() > 64) {
      error(DiagId::UnsupportedConstruct, a.name_range,
            fmt::format("'{}' has {} parameters and quantified variables; the grounder handles "
                        "up to 64",
                        a.name.text(), s.vars.size()));
      return;
    }
    const std::string key(a.name.key());
    if (task_.schema_index.count(key)) return;  // duplicate action: sema reports it
    task_.schema_index.emplace(key, static_cast<SchemaId>(task_.schemas.size()));
    task_.schemas.push_back(std::move(s));
  }

  void derived(const syntax::DerivedDecl& d) {
    DerivedRule r;
    r.range = d.range;
    auto it = task_.predicate_index.find(std::string(d.head.name.key()));
    if (it == task_.predicate_index.end()) return;
    r.head = it->second;
    Scope scope;
    scope.vars = &r.vars;
    scope.reads = &r.reads;
    scope.has_geometry = &r.has_geometry;
    params(d.head.params, scope);
    if (d.body) r.body = cond(*d.body, scope);
    std::sort(r.reads.begin(), r.reads.end());
    r.reads.erase(std::unique(r.reads.begin(), r.reads.end()), r.reads.end());
    if (r.vars.size() > 64) {
      error(DiagId::UnsupportedConstruct, d.range,
            "a derived rule with more than 64 variables cannot be grounded");
      return;
    }
    task_.derived.push_back(std::move(r));
  }

  /// Polarity of each predicate in a condition: bit 1 positive, bit 2 negative.
  void polarity(NodeRef ref, bool negative, std::map<PredId, int>& out) const {
    const CondNode& n = task_.nodes[ref];
    switch (n.kind) {
      case CondKind::kAtom:
        out[n.pred] |= negative ? 2 : 1;
        break;
      case CondKind::kNot:
        for (auto c : task_.children_of(n)) polarity(c, !negative, out);
        break;
      case CondKind::kAnd:
      case CondKind::kOr:
      case CondKind::kExists:
      case CondKind::kForall:
        for (auto c : task_.children_of(n)) polarity(c, negative, out);
        break;
      default:
        break;
    }
  }

  /// Strata: stratum(head) >= stratum(p) for positive uses of a derived p, > for negative.
  void stratify() {
    const std::size_t n = task_.predicates.size();
    std::vector<std::uint32_t> stratum(n, 0);
    std::vector<std::map<PredId, int>> uses(task_.derived.size());
    for (std::size_t r = 0; r < task_.derived.size(); ++r)
      if (task_.derived[r].body != kNoNode) polarity(task_.derived[r].body, false, uses[r]);
    const std::size_t limit = n + 1;
    bool changed = true;
    for (std::size_t round = 0; changed; ++round) {
      changed = false;
      for (std::size_t r = 0; r < task_.derived.size(); ++r) {
        const PredId h = task_.derived[r].head;
        for (const auto& [p, pol] : uses[r]) {
          if (!task_.predicates[p].derived) continue;
          const std::uint32_t need = stratum[p] + ((pol & 2) ? 1u : 0u);
          if (stratum[h] < need) {
            stratum[h] = need;
            changed = true;
          }
        }
      }
      if (changed && round > limit) {
        error(DiagId::UnstratifiedDerived, task_.derived.front().range,
              "the derived predicates depend on their own negation (a cycle through 'not'), so "
              "no stratified fixpoint exists");
        return;
      }
    }
    for (auto& r : task_.derived) {
      r.stratum = stratum[r.head];
      task_.strata = std::max(task_.strata, r.stratum + 1);
    }
    std::stable_sort(
        task_.derived.begin(), task_.derived.end(),
        [](const DerivedRule& a, const DerivedRule& b) { return a.stratum < b.stratum; });
  }

  void order_schemas() {
    task_.schema_order.resize(task_.schemas.size());
    for (SchemaId s = 0; s < task_.schemas.size(); ++s) task_.schema_order[s] = s;
    std::stable_sort(
        task_.schema_order.begin(), task_.schema_order.end(),
        [&](SchemaId a, SchemaId b) { return task_.schemas[a].name < task_.schemas[b].name; });
  }

  const world::DomainSymbols& symbols_;
  const world::World& world_;
  diag::DiagnosticEngine& diags_;
  Task task_;
  std::vector<world::TypeUnion> object_types_;
  std::map<world::TypeUnion, std::uint32_t> domain_index_;
  std::vector<PredId> effect_reads_;
  bool noted_costs_ = false;
  bool failed_ = false;
};

}  // namespace

std::optional<Task> compile_task(const world::DomainSymbols& symbols, const world::World& world,
                                 diag::DiagnosticEngine& diags) {
  return Compiler(symbols, world, diags).run();
}

}  // namespace mdesc::ground
