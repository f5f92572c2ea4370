// The state-dependent grounder: applicable actions by joins over the true atoms, commits,
// derived predicates, and the per-schema cache that makes re-queries after a commit cheap.
#include "mdesc/ground/grounder.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <numeric>
#include <utility>

#include "eval.hpp"
#include "mdesc/ground/limits.hpp"
#include "plan.hpp"
#include "reachable.hpp"
#include "tables.hpp"

namespace mdesc::ground {

// ---- GroundActionList ------------------------------------------------------------------

void GroundActionList::push(SchemaId schema, std::span<const ObjectId> args) {
  schemas_.push_back(schema);
  // Element by element: a range insert calls memmove, which costs more than the copy of the
  // two to five arguments an action has.
  for (const ObjectId o : args) args_.push_back(o);
  starts_.push_back(static_cast<std::uint32_t>(args_.size()));
}

void GroundActionList::append(const GroundActionList& other) {
  for (std::size_t i = 0; i < other.size(); ++i) {
    const ActionRef a = other[i];
    push(a.schema, a.args);
  }
}

void GroundActionList::clear() {
  schemas_.clear();
  args_.clear();
  starts_.assign(1, 0);
}

GroundAction GroundActionList::value(std::size_t i) const {
  const ActionRef a = (*this)[i];
  return {a.schema, {a.args.begin(), a.args.end()}};
}

namespace {

/// Bits needed to write every value below `n`.
unsigned bits_for(std::size_t n) {
  unsigned b = 0;
  while (b < 64 && (std::size_t{1} << b) < n) ++b;
  return b;
}

/// Sorts (key, index) pairs by key, then index, when every key is below 2^key_bits: a least
/// significant digit radix sort, 11 bits a pass. Stable, and the pairs come in index order,
/// so the result is the one std::sort gives; on satellite's 430,000 actions it takes a
/// quarter of std::sort's time (its comparisons branch unpredictably on random keys).
using KeyedList = std::vector<std::pair<std::uint64_t, std::uint32_t>,
                              LargeAllocator<std::pair<std::uint64_t, std::uint32_t>>>;

void radix_sort(KeyedList& keyed, unsigned key_bits) {
  constexpr unsigned kDigitBits = 11;
  constexpr std::size_t kBuckets = std::size_t{1} << kDigitBits;
  if (keyed.size() < 256) {  // a few passes over 2,048 buckets cost more than sorting
    std::sort(keyed.begin(), keyed.end());
    return;
  }
  KeyedList buffer(keyed.size());
  std::vector<std::size_t> start(kBuckets);
  for (unsigned shift = 0; shift < key_bits; shift += kDigitBits) {
    std::fill(start.begin(), start.end(), 0);
    for (const auto& k : keyed) ++start[(k.first >> shift) & (kBuckets - 1)];
    std::size_t at = 0;
    for (std::size_t& b : start) at += std::exchange(b, at);
    for (const auto& k : keyed) buffer[start[(k.first >> shift) & (kBuckets - 1)]++] = k;
    keyed.swap(buffer);
  }
}

}  // namespace

void GroundActionList::sort(const Task& task) {
  std::vector<std::uint32_t> schema_rank(task.schemas.size());
  for (std::uint32_t r = 0; r < task.schema_order.size(); ++r)
    schema_rank[task.schema_order[r]] = r;
  std::vector<std::size_t, LargeAllocator<std::size_t>> order(size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  // The order is (schema rank, rank of argument 1, 2, ...); a schema fixes the number of
  // arguments. When that fits in 64 bits, sort on packed keys: one integer compare instead of
  // a walk through two rank tables per comparison.
  std::size_t arity = 0;
  for (std::size_t i = 0; i < size(); ++i)
    arity = std::max<std::size_t>(arity, starts_[i + 1] - starts_[i]);
  const unsigned schema_bits = bits_for(task.schemas.size());
  const unsigned object_bits = std::max(1u, bits_for(task.object_names.size()));
  if (schema_bits + arity * object_bits <= 64) {
    KeyedList keyed(size());
    for (std::size_t i = 0; i < size(); ++i) {
      const ActionRef a = (*this)[i];
      std::uint64_t key = schema_rank[a.schema];
      for (std::size_t k = 0; k < arity; ++k)
        key = (key << object_bits) | (k < a.args.size() ? task.object_rank[a.args[k]] : 0u);
      keyed[i] = {key, static_cast<std::uint32_t>(i)};
    }
    radix_sort(keyed, schema_bits + static_cast<unsigned>(arity) * object_bits);
    for (std::size_t i = 0; i < size(); ++i) order[i] = keyed[i].second;
  } else {
    std::sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) {
      const ActionRef a = (*this)[x], b = (*this)[y];
      if (a.schema != b.schema) return schema_rank[a.schema] < schema_rank[b.schema];
      for (std::size_t k = 0; k < a.args.size() && k < b.args.size(); ++k)
        if (a.args[k] != b.args[k])
          return task.object_rank[a.args[k]] < task.object_rank[b.args[k]];
      return a.args.size() < b.args.size();
    });
  }
  GroundActionList sorted;
  sorted.schemas_.reserve(size());
  sorted.args_.reserve(args_.size());
  sorted.starts_.reserve(size() + 1);
  for (std::size_t i : order) {
    const ActionRef a = (*this)[i];
    sorted.push(a.schema, a.args);
  }
  *this = std::move(sorted);
}

std::string spell(const Task& task, ActionRef action) {
  std::string s = "(" + task.schemas[action.schema].name;
  for (ObjectId o : action.args) s += " " + task.object_names[o];
  return s + ")";
}

diag::Expected<GroundAction> parse_action(const Task& task, std::string_view text) {
  std::vector<std::string> words;
  std::string current;
  for (char c : text) {
    if (c == '(' || c == ')' || c == ' ' || c == '\t' || c == '\n' || c == '\r') {
      if (!current.empty()) words.push_back(std::move(current));
      current.clear();
    } else {
      current += c;
    }
  }
  if (!current.empty()) words.push_back(current);
  auto fail = [](std::string message) {
    return diag::failure(diag::DiagId::BadOptionValue, std::move(message));
  };
  auto unknown = [&](std::string_view what, const std::string& word,
                     const std::vector<std::string>& names) {
    const std::string near = world::closest_name(word, names);
    return fail(fmt::format("unknown {} '{}'{}", what, word,
                            near.empty() ? std::string() : "; did you mean '" + near + "'?"));
  };
  if (words.empty()) return fail("empty action; write it as \"pick sponge1 table1 jaco\"");
  auto schema = task.find_schema(words[0]);
  if (!schema) {
    std::vector<std::string> names;
    for (const auto& s : task.schemas) names.push_back(s.name);
    return unknown("action", words[0], names);
  }
  const Schema& s = task.schemas[*schema];
  if (words.size() - 1 != s.param_count)
    return fail(fmt::format("'{}' takes {} argument{}, got {}", s.name, s.param_count,
                            s.param_count == 1 ? "" : "s", words.size() - 1));
  GroundAction a{*schema, {}};
  for (std::size_t k = 1; k < words.size(); ++k) {
    auto o = task.find_object(words[k]);
    if (!o) return unknown("object", words[k], task.object_names);
    a.args.push_back(*o);
  }
  return a;
}

// ---- Grounder --------------------------------------------------------------------------

struct Grounder::Impl {
  const Task& task;
  TupleTable atoms;
  AtomSet truth;
  FactIndex index;
  std::vector<std::optional<descriptor::AttributeValue>> attributes;
  std::vector<ExactPlan> schema_plans;
  std::vector<ExactPlan> derived_plans;
  std::vector<std::vector<SchemaId>> readers;  // per predicate: schemas whose precondition reads it
  std::vector<bool> feeds_derived;             // per predicate: read by a derived rule
  std::vector<AtomId> derived_true;            // sorted
  std::vector<GroundActionList> per_schema;
  std::vector<bool> dirty;
  bool any_dirty = true;
  GroundActionList combined;
  GrounderStats stats;
  mutable std::vector<std::uint32_t> binding;

  explicit Impl(const Task& t) : task(t), attributes(t.attributes) {
    std::vector<std::uint32_t> arity;
    for (const auto& p : task.predicates) arity.push_back(p.arity);
    const std::vector<std::uint8_t> indexed(arity.size(), 1);
    index.reset(arity, indexed, static_cast<std::uint32_t>(task.object_names.size()), true);
    std::size_t slots = 1;
    readers.resize(task.predicates.size());
    feeds_derived.assign(task.predicates.size(), false);
    for (SchemaId s = 0; s < task.schemas.size(); ++s) {
      const Schema& schema = task.schemas[s];
      const std::uint64_t params = schema.param_count >= 64
                                       ? ~std::uint64_t{0}
                                       : (std::uint64_t{1} << schema.param_count) - 1;
      schema_plans.push_back(plan_exact(task, schema.vars, params, schema.precondition));
      for (PredId p : schema.reads) readers[p].push_back(s);
      slots = std::max(slots, schema.vars.size());
    }
    for (const auto& r : task.derived) {
      const std::uint32_t arity_of_head = task.predicates[r.head].arity;
      const std::uint64_t head =
          arity_of_head >= 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << arity_of_head) - 1;
      derived_plans.push_back(plan_exact(task, r.vars, head, r.body));
      for (PredId p : r.reads) feeds_derived[p] = true;
      slots = std::max(slots, r.vars.size());
    }
    binding.assign(slots, 0);
    per_schema.resize(task.schemas.size());
    dirty.assign(task.schemas.size(), true);
    load(task.init);
  }

  Evaluator evaluator(WorkBudget* budget = nullptr) const {
    return Evaluator(task, atoms, truth,
                     Geometry{&attributes, task.attribute_names.size(), &task.reachability},
                     budget);
  }

  AtomId intern(PredId pred, std::span<const ObjectId> args) {
    return atoms.insert(pred, args).first;
  }

  bool set_true(AtomId a) {
    if (!truth.set(a)) return false;
    index.add(a, atoms.tag(a), atoms.values(a));
    return true;
  }
  bool set_false(AtomId a) {
    if (!truth.reset(a)) return false;
    index.remove(a, atoms.tag(a), atoms.values(a));
    return true;
  }

  void load(std::span<const GroundAtom> facts) {
    for (const auto& f : facts)
      if (!task.predicates[f.pred].derived) set_true(intern(f.pred, f.args));
    update_derived(nullptr);
    std::fill(dirty.begin(), dirty.end(), true);
    any_dirty = true;
  }

  /// Runs one exact join; `emit(binding)` receives each satisfying binding.
  template <class Emit>
  void run_exact(const ExactPlan& plan, Emit& emit, WorkBudget* budget = nullptr) const {
    const Evaluator eval = evaluator(budget);
    auto filter = [&](std::uint32_t id, std::uint32_t* b) {
      if (budget && !budget->spend()) throw WorkBudgetSpent{};
      for (NodeRef n : plan.filters[id])
        if (!eval.holds(n, b)) return false;
      return true;
    };
    Join<decltype(filter), Emit> join(plan.join, index, atoms, filter, emit);
    join.run(binding.data());
  }

  void compute_schema(SchemaId s, GroundActionList& out) const {
    const std::uint32_t n = task.schemas[s].param_count;
    WorkBudget budget{0, max_work()};
    auto emit = [&](const std::uint32_t* b) {
      if (!budget.spend()) throw WorkBudgetSpent{};
      out.push(s, {b, n});
    };
    try {
      run_exact(schema_plans[s], emit, budget.limit ? &budget : nullptr);
    } catch (const WorkBudgetSpent&) {
      out.clear();
      throw GroundingLimitExceeded(task, s, budget.limit);
    }
  }

  /// Recomputes the derived atoms (stratum by stratum, to a fixpoint) and records in
  /// `changed` the predicates whose derived atoms differ from before.
  void update_derived(std::vector<bool>* changed) {
    if (task.derived.empty()) return;
    ++stats.derived_recomputed;
    const std::vector<AtomId> before = derived_true;
    for (AtomId a : derived_true) set_false(a);
    derived_true.clear();
    std::vector<AtomId> fresh;
    std::size_t r = 0;
    while (r < task.derived.size()) {
      std::size_t end = r;
      while (end < task.derived.size() && task.derived[end].stratum == task.derived[r].stratum)
        ++end;
      for (;;) {  // naive rounds within the stratum until nothing new
        fresh.clear();
        for (std::size_t k = r; k < end; ++k) {
          const PredId head = task.derived[k].head;
          const std::uint32_t arity = task.predicates[head].arity;
          auto emit = [&](const std::uint32_t* b) {
            const AtomId a = intern(head, {b, arity});
            if (!truth.test(a)) fresh.push_back(a);
          };
          run_exact(derived_plans[k], emit);
        }
        bool any = false;
        for (AtomId a : fresh)
          if (set_true(a)) {
            derived_true.push_back(a);
            any = true;
          }
        if (!any) break;
      }
      r = end;
    }
    std::sort(derived_true.begin(), derived_true.end());
    if (!changed) return;
    std::vector<AtomId> diff;
    std::set_symmetric_difference(before.begin(), before.end(), derived_true.begin(),
                                  derived_true.end(), std::back_inserter(diff));
    for (AtomId a : diff) (*changed)[atoms.tag(a)] = true;
  }

  void mark(const std::vector<bool>& changed) {
    for (PredId p = 0; p < changed.size(); ++p) {
      if (!changed[p]) continue;
      for (SchemaId s : readers[p]) {
        dirty[s] = true;
        any_dirty = true;
      }
    }
  }

  /// Collects the effects of `node` under `b` (conditions read the current state).
  void collect(NodeRef ref, std::uint32_t* b, std::vector<AtomId>& adds,
               std::vector<AtomId>& deletes) {
    const EffNode& n = task.effects[ref];
    switch (n.kind) {
      case EffKind::kNone:
        return;
      case EffKind::kAdd:
      case EffKind::kDelete: {
        std::vector<ObjectId> args;
        for (const Term& t : task.terms_of(n)) args.push_back(t.is_var ? b[t.value] : t.value);
        if (n.kind == EffKind::kAdd) {
          adds.push_back(intern(n.pred, args));
        } else if (auto a = atoms.find(n.pred, args)) {
          deletes.push_back(*a);
        }
        return;
      }
      case EffKind::kAnd:
        for (auto c : task.children_of(n)) collect(c, b, adds, deletes);
        return;
      case EffKind::kWhen:
        if (evaluator().holds(n.cond, b)) collect(task.children[n.first_child], b, adds, deletes);
        return;
      case EffKind::kForall:
        forall(n, 0, b, adds, deletes);
        return;
    }
  }

  void forall(const EffNode& n, std::uint32_t k, std::uint32_t* b, std::vector<AtomId>& adds,
              std::vector<AtomId>& deletes) {
    if (k == n.var_count) {
      collect(task.children[n.first_child], b, adds, deletes);
      return;
    }
    const std::uint32_t slot = task.var_slots[n.first_var + k];
    for (ObjectId o : task.quantified_domain(n.first_var, k).objects) {
      b[slot] = o;
      forall(n, k + 1, b, adds, deletes);
    }
  }

  GroundAtom atom_value(AtomId a) const {
    auto v = atoms.values(a);
    return {atoms.tag(a), {v.begin(), v.end()}};
  }
};

Grounder::Grounder(const Task& task) : impl_(std::make_unique<Impl>(task)) {}
Grounder::~Grounder() = default;
Grounder::Grounder(Grounder&&) noexcept = default;
Grounder& Grounder::operator=(Grounder&&) noexcept = default;

const Task& Grounder::task() const { return impl_->task; }
const GrounderStats& Grounder::stats() const { return impl_->stats; }

const GroundActionList& Grounder::applicable() {
  Impl& m = *impl_;
  ++m.stats.queries;
  if (!m.any_dirty) return m.combined;
  for (SchemaId s = 0; s < m.task.schemas.size(); ++s) {
    if (!m.dirty[s]) continue;
    m.per_schema[s].clear();
    m.compute_schema(s, m.per_schema[s]);
    m.per_schema[s].sort(m.task);
    m.dirty[s] = false;
    ++m.stats.schemas_recomputed;
  }
  m.combined.clear();
  for (SchemaId s : m.task.schema_order) m.combined.append(m.per_schema[s]);
  m.any_dirty = false;
  return m.combined;
}

GroundActionList Grounder::applicable_from_scratch() const {
  GroundActionList out;
  for (SchemaId s : impl_->task.schema_order) impl_->compute_schema(s, out);
  out.sort(impl_->task);
  return out;
}

bool Grounder::is_applicable(ActionRef action) const {
  const Impl& m = *impl_;
  const Schema& s = m.task.schemas[action.schema];
  if (action.args.size() != s.param_count) return false;
  for (std::uint32_t k = 0; k < s.param_count; ++k) {
    if (!m.task.domains[s.vars[k].domain].member[action.args[k]]) return false;
    m.binding[k] = action.args[k];
  }
  return s.precondition == kNoNode || m.evaluator().holds(s.precondition, m.binding.data());
}

StateChange Grounder::apply(ActionRef action) {
  Impl& m = *impl_;
  const Schema& s = m.task.schemas[action.schema];
  StateChange change;
  if (s.effect == kNoNode || action.args.size() != s.param_count) return change;
  std::vector<std::uint32_t> b(std::max<std::size_t>(s.vars.size(), 1));
  std::copy(action.args.begin(), action.args.end(), b.begin());
  std::vector<AtomId> adds, deletes;
  m.collect(s.effect, b.data(), adds, deletes);
  std::sort(adds.begin(), adds.end());
  adds.erase(std::unique(adds.begin(), adds.end()), adds.end());
  std::vector<bool> changed(m.task.predicates.size(), false);
  bool feeds = false;
  for (AtomId a : deletes) {
    if (std::binary_search(adds.begin(), adds.end(), a) || !m.set_false(a)) continue;
    change.deleted.push_back(m.atom_value(a));
    changed[m.atoms.tag(a)] = true;
    feeds = feeds || m.feeds_derived[m.atoms.tag(a)];
  }
  for (AtomId a : adds) {
    if (!m.set_true(a)) continue;
    change.added.push_back(m.atom_value(a));
    changed[m.atoms.tag(a)] = true;
    feeds = feeds || m.feeds_derived[m.atoms.tag(a)];
  }
  if (feeds) m.update_derived(&changed);
  m.mark(changed);
  return change;
}

void Grounder::set_attribute(ObjectId object, AttributeId attribute,
                             const descriptor::AttributeValue& value) {
  Impl& m = *impl_;
  m.attributes[object * m.task.attribute_names.size() + attribute] = value;
  const bool geometric_derived = std::any_of(m.task.derived.begin(), m.task.derived.end(),
                                             [](const DerivedRule& r) { return r.has_geometry; });
  std::vector<bool> changed(m.task.predicates.size(), false);
  if (geometric_derived) m.update_derived(&changed);
  m.mark(changed);
  for (SchemaId s = 0; s < m.task.schemas.size(); ++s)
    if (m.task.schemas[s].has_geometry) {
      m.dirty[s] = true;
      m.any_dirty = true;
    }
}

bool Grounder::holds(PredId pred, std::span<const ObjectId> args) const {
  auto a = impl_->atoms.find(pred, args);
  return a && impl_->truth.test(*a);
}

std::vector<GroundAtom> Grounder::facts() const {
  const Impl& m = *impl_;
  std::vector<GroundAtom> out;
  for (PredId p = 0; p < m.task.predicates.size(); ++p)
    for (AtomId a : m.index.all(p)) out.push_back(m.atom_value(a));
  std::sort(out.begin(), out.end(), [](const GroundAtom& x, const GroundAtom& y) {
    return x.pred != y.pred ? x.pred < y.pred : x.args < y.args;
  });
  return out;
}

void Grounder::reset(std::span<const GroundAtom> facts) {
  Impl& m = *impl_;
  for (PredId p = 0; p < m.task.predicates.size(); ++p) {
    const std::vector<AtomId> all(m.index.all(p).begin(), m.index.all(p).end());
    for (AtomId a : all) m.set_false(a);
  }
  m.derived_true.clear();
  m.load(facts);
}

GroundActionList Grounder::reachable() const {
  const Impl& m = *impl_;
  std::vector<GroundAtom> start;
  for (PredId p = 0; p < m.task.predicates.size(); ++p) {
    if (m.task.predicates[p].derived) continue;
    for (AtomId a : m.index.all(p)) start.push_back(m.atom_value(a));
  }
  return relaxed_reachable(
      m.task, start, Geometry{&m.attributes, m.task.attribute_names.size(), &m.task.reachability});
}

GroundActionList reachable_actions(const Task& task) {
  return relaxed_reachable(
      task, task.init, Geometry{&task.attributes, task.attribute_names.size(), &task.reachability});
}

std::vector<SchemaId> never_applicable_schemas(const Task& task, std::uint64_t budget) {
  const GroundActionList possible = relaxed_reachable(
      task, task.init, Geometry{&task.attributes, task.attribute_names.size(), &task.reachability},
      /*require_effect=*/false, budget);
  std::vector<bool> seen(task.schemas.size(), false);
  for (const ActionRef a : possible) seen[a.schema] = true;
  std::vector<SchemaId> never;
  for (SchemaId s = 0; s < task.schemas.size(); ++s)
    if (!seen[s]) never.push_back(s);
  return never;
}

}  // namespace mdesc::ground
