#include "mdesc/sema/domain_model.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <string>

#include "mdesc/sema/type_spelling.hpp"
#include "suggest.hpp"
#include "typed_list.hpp"

namespace mdesc::sema {

using diag::DiagId;
using syntax::TypedName;

// ---------------------------------------------------------------------------------------
// Typed lists

void report_unknown_type(const DomainModel& tables, const syntax::Name& name,
                         diag::DiagnosticEngine& diags, Suggester& suggest) {
  const auto meant = suggest.closest(name.key(), NameKind::kType);
  std::string fix;
  if (meant) {
    const TypeInfo& t = tables.type(*tables.find_type(*meant));
    fix = std::string(t.decl ? t.decl->text() : t.name);
  }
  auto& d =
      diags.report(DiagId::UndeclaredType, name.range,
                   meant ? fmt::format("unknown type '{}'; did you mean '{}'?", name.text(), fix)
                         : fmt::format("unknown type '{}'", name.text()));
  if (meant) d.fixit(name.range, fix);
  if (tables.type_count() == 1)
    d.note("the domain declares no types; declare them in (:types ...)");
}

std::string ListContext::owner_text() const {
  if (owner_name.empty()) return std::string(owner);
  return fmt::format("{} '{}'", owner, owner_name);
}

std::vector<TypeSet> resolve_typed_list(const DomainModel& tables, std::span<const TypedName> list,
                                        diag::DiagnosticEngine* diags, Suggester* suggest,
                                        DiagId duplicate_id, const ListContext& context) {
  std::vector<TypeSet> out;
  out.reserve(list.size());
  resolve_typed_list_into(out, tables, list, diags, suggest, duplicate_id, context);
  return out;
}

void resolve_typed_list_into(std::vector<TypeSet>& out, const DomainModel& tables,
                             std::span<const TypedName> list, diag::DiagnosticEngine* diags,
                             Suggester* suggest, DiagId duplicate_id, const ListContext& context) {
  std::uint32_t last_reported_begin = 0xffffffffu;
  // Short lists (parameters) are searched linearly; long ones (constants, objects) hashed.
  NameIndex seen;
  const bool hashed = list.size() > 16;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const TypedName& entry = list[i];
    TypeSet types = tables.resolve(entry);
    if (diags) {
      for (std::size_t k = 0; k < types.size(); ++k) {
        if (types[k] != kUnresolvedType) continue;
        const syntax::Name& t = entry.types[k];
        if (t.range.begin == last_reported_begin) continue;  // `a b - t`: report `t` once
        last_reported_begin = t.range.begin;
        if (suggest) report_unknown_type(tables, t, *diags, *suggest);
      }
      const TypedName* first = nullptr;
      if (hashed) {
        auto [at, inserted] = seen.emplace(entry.name.key(), static_cast<std::uint32_t>(i));
        if (!inserted) first = &list[at];
      } else {
        for (std::size_t j = 0; j < i && !first; ++j)
          if (list[j].name.key() == entry.name.key()) first = &list[j];
      }
      if (first) {
        auto& d = diags->report(
            duplicate_id, entry.name.range,
            context.owner.empty()
                ? fmt::format("{} '{}' is declared twice", context.what, entry.name.text())
                : fmt::format("{} '{}' is declared twice in {}", context.what, entry.name.text(),
                              context.owner_text()));
        d.note("first declared here", first->name.range);
      }
    }
    out.push_back(std::move(types));
  }
}

std::string list_names(std::span<const TypedName> list) {
  if (list.empty()) return "none";
  std::string s;
  for (const auto& p : list) {
    if (!s.empty()) s += ' ';
    s += p.name.text();
  }
  return s;
}

// ---------------------------------------------------------------------------------------
// Queries

std::optional<TypeId> DomainModel::find_type(std::string_view key) const {
  return type_index_.find(key);
}

std::string_view DomainModel::type_name(TypeId id) const {
  return id == kUnresolvedType ? std::string_view("?") : types_[id].name;
}

bool DomainModel::is_subtype(TypeId sub, TypeId super) const {
  if (sub == kUnresolvedType || super == kUnresolvedType) return true;
  if (sub == super || super == kObjectType) return true;
  if (types_[sub].unresolved_ancestry) return true;
  if (pre_[super] <= pre_[sub] && post_[sub] <= post_[super]) return true;
  return multi_parent_chain_[sub] && is_subtype_slow(sub, super);
}

bool DomainModel::is_subtype_slow(TypeId sub, TypeId super) const {
  // Upward walk over every parent; the graph is acyclic (cycles were cut when building).
  std::vector<TypeId> stack{sub};
  std::vector<TypeId> visited;
  while (!stack.empty()) {
    TypeId t = stack.back();
    stack.pop_back();
    if (t == super) return true;
    if (std::find(visited.begin(), visited.end(), t) != visited.end()) continue;
    visited.push_back(t);
    for (TypeId p : types_[t].parents) stack.push_back(p);
  }
  return false;
}

bool DomainModel::compatible(const TypeSet& actual, const TypeSet& expected) const {
  for (TypeId a : actual)
    for (TypeId e : expected)
      if (is_subtype(a, e) || is_subtype(e, a)) return true;
  return actual.empty() || expected.empty();
}

bool DomainModel::subsumed(const TypeSet& actual, const TypeSet& expected) const {
  for (TypeId a : actual) {
    bool ok = false;
    for (TypeId e : expected) ok = ok || is_subtype(a, e);
    if (!ok) return false;
  }
  return true;
}

TypeSet DomainModel::resolve(const TypedName& typed) const {
  if (typed.types.empty()) return {kObjectType};
  TypeSet out;
  for (const auto& t : typed.types) {
    auto id = find_type(t.key());
    out.push_back(id ? *id : kUnresolvedType);
  }
  return out;
}

std::string DomainModel::describe(const TypeSet& types) const {
  return spell_types({types.begin(), types.size()}, [&](TypeId t) { return type_name(t); });
}

const ConstantInfo* DomainModel::find_constant(std::string_view key) const {
  auto i = constant_index_.find(key);
  return i ? &constants_[*i] : nullptr;
}

const SignatureInfo* DomainModel::find_predicate(std::string_view key) const {
  auto i = predicate_index_.find(key);
  return i ? &predicates_[*i] : nullptr;
}

const SignatureInfo* DomainModel::find_function(std::string_view key) const {
  auto i = function_index_.find(key);
  return i ? &functions_[*i] : nullptr;
}

std::span<const AttributeInfo* const> DomainModel::attributes_named(std::string_view key) const {
  auto i = attribute_index_.find(key);
  if (!i) return {};
  return attribute_groups_[*i];
}

const AttributeInfo* DomainModel::find_attribute(std::string_view key, TypeId type) const {
  for (const AttributeInfo* a : attributes_named(key))
    for (TypeId t : a->types)
      if (t != kUnresolvedType && is_subtype(type, t)) return a;
  return nullptr;
}

std::vector<const AttributeInfo*> DomainModel::attributes_of(TypeId type) const {
  std::vector<const AttributeInfo*> out;
  for (const auto& a : attributes_)
    for (TypeId t : a.types)
      if (t != kUnresolvedType && is_subtype(type, t)) {
        out.push_back(&a);
        break;
      }
  return out;
}

const syntax::Action* DomainModel::find_action(std::string_view key) const {
  auto i = action_index_.find(key);
  return i ? &domain_->actions[*i] : nullptr;
}

std::vector<std::string_view> DomainModel::type_names() const {
  std::vector<std::string_view> v;
  for (const auto& t : types_) v.push_back(t.name);
  return v;
}
std::vector<std::string_view> DomainModel::constant_names() const {
  std::vector<std::string_view> v;
  for (const auto& c : constants_) v.push_back(c.decl->name.key());
  return v;
}
std::vector<std::string_view> DomainModel::predicate_names() const {
  std::vector<std::string_view> v;
  for (const auto& p : predicates_) v.push_back(p.name->key());
  return v;
}
std::vector<std::string_view> DomainModel::function_names() const {
  std::vector<std::string_view> v;
  for (const auto& f : functions_) v.push_back(f.name->key());
  return v;
}
std::vector<std::string_view> DomainModel::attribute_names() const {
  std::vector<std::string_view> v;
  for (const auto& a : attributes_) v.push_back(a.decl->name.key());
  return v;
}

// ---------------------------------------------------------------------------------------
// Building

class DomainModel::Builder {
 public:
  Builder(DomainModel& t, const syntax::Domain& d, diag::DiagnosticEngine* diags)
      : t_(t), d_(d), diags_(diags), suggest_(t) {}

  void run() {
    t_.domain_ = &d_;
    declare_types();
    resolve_parents();
    cut_cycles();
    number_tree();
    declare_constants();
    declare_signatures(d_.predicates, t_.predicates_, t_.predicate_param_types_,
                       t_.predicate_index_, DiagId::DuplicatePredicate, "predicate");
    declare_functions();
    declare_attributes();
    for (const auto& dd : d_.derived)
      if (auto i = t_.predicate_index_.find(dd.head.name.key())) t_.predicates_[*i].derived = true;
  }

 private:
  void declare_types() {
    t_.types_.push_back(TypeInfo{"object", nullptr, {}, false, false});
    t_.type_index_.reserve(d_.types.size() + 1);
    t_.type_index_.emplace("object", kObjectType);
    for (const auto& entry : d_.types) {
      if (entry.name.key() == "object") continue;  // the implicit root, sometimes listed
      auto [id, inserted] =
          t_.type_index_.emplace(entry.name.key(), static_cast<TypeId>(t_.types_.size()));
      if (inserted) {
        t_.types_.push_back(TypeInfo{entry.name.key(), &entry.name, {}, false, false});
        entries_.emplace_back();
      }
      entries_[id - 1].push_back(&entry);
    }
    declare_implicit_parents();
  }

  // A parent that is never declared itself (`truck - vehicle` with no `vehicle` of its own) is
  // a type all the same, a subtype of object, as Fast Downward and the other planners take it.
  // Each is reported once, as a warning; one close to a declared type is a typo, reported at
  // every place it is written with the fix-it, and its subtypes' ancestry is not trusted.
  void declare_implicit_parents() {
    const std::size_t declared = t_.types_.size();
    for (std::size_t i = 0; i + 1 < declared; ++i)
      for (const TypedName* entry : entries_[i])
        for (const auto& p : entry->types)
          if (t_.type_index_.emplace(p.key(), static_cast<TypeId>(t_.types_.size())).second)
            t_.types_.push_back(TypeInfo{p.key(), &p, {kObjectType}, false, true});
    entries_.resize(t_.types_.size() - 1);  // an implicit type has no declaration of its own
    declared_type_names_.clear();
    for (std::size_t k = 0; k < declared; ++k) declared_type_names_.push_back(t_.types_[k].name);
  }

  /// Reports the use `p` (a parent of `child`) of the implicit type `id`; one that looks like
  /// a typo of a declared type marks `id`'s ancestry as unknown.
  void report_implicit_parent(const syntax::Name& p, const TypedName& child, TypeId id) {
    TypeInfo& parent = t_.types_[id];
    const auto meant = suggest_.closest(p.key(), declared_type_names_);
    if (meant) parent.unresolved_ancestry = true;
    if (!diags_ || (!meant && parent.decl != &p)) return;
    auto& d = diags_->report(
        DiagId::UnknownParentType, p.range,
        fmt::format("parent type '{}' of '{}' is not declared{}", p.text(), child.name.text(),
                    meant ? fmt::format("; did you mean '{}'?", spelling(*meant))
                          : std::string("; it is taken as a type of its own, below object")));
    if (meant)
      d.fixit(p.range, std::string(spelling(*meant)));
    else
      d.note(fmt::format("declare it, e.g. '{} - object' in (:types ...)", p.text()));
  }

  std::string_view spelling(std::string_view key) const {
    const TypeInfo& t = t_.types_[*t_.find_type(key)];
    return t.decl ? t.decl->text() : t.name;
  }

  // A type declared again with another parent gains that parent (`area - object` and later
  // `area crate - surface`, as in IPC storage): that is how PDDL writes multiple inheritance,
  // and what planners do with it. Only a repeat that adds nothing is reported, as a warning.
  void resolve_parents() {
    std::uint32_t last_reported = 0xffffffffu;
    for (std::size_t i = 0; i < entries_.size(); ++i) {
      TypeInfo& info = t_.types_[i + 1];
      for (std::size_t e = 0; e < entries_[i].size(); ++e) {
        const TypedName& entry = *entries_[i][e];
        bool adds = e == 0;
        for (const auto& p : entry.types) {
          auto id = t_.find_type(p.key());
          if (!id) continue;  // every parent is declared, explicitly or implicitly
          if (t_.types_[*id].implicit) {
            if (p.range.begin != last_reported) {
              last_reported = p.range.begin;  // `a b - t`: `t` is written once
              report_implicit_parent(p, entry, *id);
            }
            if (t_.types_[*id].unresolved_ancestry) info.unresolved_ancestry = true;
          }
          if (std::find(info.parents.begin(), info.parents.end(), *id) == info.parents.end()) {
            info.parents.push_back(*id);
            adds = true;
          }
        }
        if (!adds && diags_)
          diags_
              ->report(
                  DiagId::DuplicateType, entry.name.range,
                  fmt::format("type '{}' is declared again with nothing new", entry.name.text()))
              .note("first declared here", entries_[i][0]->name.range);
      }
      // `object` is everyone's ancestor: as an explicit parent next to others it only slows
      // subtype tests down.
      if (info.parents.size() > 1) std::erase(info.parents, kObjectType);
      if (info.parents.empty()) info.parents.push_back(kObjectType);
    }
  }

  // Iterative depth-first search over parent edges; a back edge closes a cycle, which is
  // reported once and cut so that every later walk terminates.
  void cut_cycles() {
    const std::size_t n = t_.types_.size();
    std::vector<std::uint8_t> state(n, 0);  // 0 new, 1 on stack, 2 done
    struct Frame {
      TypeId type;
      std::size_t next;
    };
    std::vector<Frame> stack;
    for (TypeId root = 1; root < n; ++root) {
      if (state[root]) continue;
      stack.push_back({root, 0});
      state[root] = 1;
      while (!stack.empty()) {
        Frame& f = stack.back();
        auto& parents = t_.types_[f.type].parents;
        if (f.next == parents.size()) {
          state[f.type] = 2;
          stack.pop_back();
          continue;
        }
        const TypeId p = parents[f.next];
        if (state[p] == 1) {
          report_cycle(stack, p);
          TypeInfo& child = t_.types_[f.type];
          child.parents.erase(child.parents.begin() + static_cast<std::ptrdiff_t>(f.next));
          if (child.parents.empty()) child.parents.push_back(kObjectType);
          // Every type on the cycle has an ancestry that cannot be trusted.
          for (auto it = stack.rbegin(); it != stack.rend(); ++it) {
            t_.types_[it->type].unresolved_ancestry = true;
            if (it->type == p) break;
          }
          continue;
        }
        ++f.next;
        if (state[p] == 0) {
          state[p] = 1;
          stack.push_back({p, 0});
        }
      }
    }
  }

  template <class Frame>
  void report_cycle(const std::vector<Frame>& stack, TypeId closes_at) {
    if (!diags_) return;
    // The path from `closes_at` down the stack to the current type, then back to the start.
    std::size_t start = stack.size();
    while (start > 0 && stack[start - 1].type != closes_at) --start;
    if (start > 0) --start;
    std::string path;
    for (std::size_t i = start; i < stack.size(); ++i) {
      path += t_.types_[stack[i].type].name;
      path += " - ";
    }
    path += t_.types_[closes_at].name;
    const TypeInfo& last = t_.types_[stack.back().type];
    auto& d =
        diags_->report(DiagId::TypeCycle, last.decl->range,
                       fmt::format("type '{}' is its own ancestor: {}", last.decl->text(), path));
    d.note("each type must descend from 'object' without coming back to itself");
  }

  void number_tree() {
    const std::size_t n = t_.types_.size();
    std::vector<std::vector<TypeId>> children(n);
    for (TypeId i = 1; i < n; ++i) children[t_.types_[i].parents.front()].push_back(i);
    t_.pre_.assign(n, 0);
    t_.post_.assign(n, 0);
    t_.multi_parent_chain_.assign(n, 0);
    std::uint32_t counter = 0;
    std::vector<std::pair<TypeId, std::size_t>> stack{{kObjectType, 0}};
    t_.pre_[kObjectType] = counter++;
    while (!stack.empty()) {
      auto& [type, next] = stack.back();
      if (next == children[type].size()) {
        t_.post_[type] = counter++;
        stack.pop_back();
        continue;
      }
      const TypeId child = children[type][next++];
      t_.pre_[child] = counter++;
      t_.multi_parent_chain_[child] =
          static_cast<char>(t_.multi_parent_chain_[type] || t_.types_[child].parents.size() > 1);
      stack.emplace_back(child, 0);
    }
  }

  void declare_constants() {
    auto types = resolve_typed_list(t_, d_.constants, diags_, &suggest_, DiagId::DuplicateConstant,
                                    {"constant", ""});
    t_.constant_index_.reserve(d_.constants.size());
    for (std::size_t i = 0; i < d_.constants.size(); ++i) {
      const bool inserted =
          t_.constant_index_
              .emplace(d_.constants[i].name.key(), static_cast<std::uint32_t>(t_.constants_.size()))
              .second;
      if (inserted) t_.constants_.push_back(ConstantInfo{&d_.constants[i], std::move(types[i])});
    }
  }

  // The parameter types of every declaration go into one vector, `pool` (a malloc per
  // predicate would be 30k of them in a large domain, and as many frees); each entry's
  // span into it is set once the pool no longer grows.
  template <class Decl>
  void declare_signatures(const std::vector<Decl>& decls, std::vector<SignatureInfo>& table,
                          std::vector<TypeSet>& pool, NameIndex& index, DiagId duplicate_id,
                          std::string_view what) {
    index.reserve(decls.size());
    table.reserve(decls.size());
    std::vector<std::size_t> first_type;  // per table entry: where its types start in `pool`
    first_type.reserve(decls.size());
    // The pool's size is known: filled without growing, it is written once (growing a pool of
    // 50k entries by doubling copied it and touched twice its pages).
    std::size_t params = 0;
    for (const auto& decl : decls) params += decl.params.size();
    pool.reserve(pool.size() + params);
    for (const auto& decl : decls) {
      const std::size_t begin = pool.size();
      resolve_typed_list_into(pool, t_, decl.params, diags_, &suggest_,
                              DiagId::DuplicateParameterName,
                              {"parameter", what, decl.name.text()});
      SignatureInfo info;
      info.name = &decl.name;
      info.params = decl.params;
      info.range = decl.range;
      auto [first, inserted] =
          index.emplace(decl.name.key(), static_cast<std::uint32_t>(table.size()));
      if (inserted) {
        table.push_back(std::move(info));
        first_type.push_back(begin);
      } else if (diags_) {
        diags_
            ->report(duplicate_id, decl.name.range,
                     fmt::format("{} '{}' is declared twice", what, decl.name.text()))
            .note(fmt::format("first declared here with {}", count_params(table[first])),
                  table[first].name->range);
      }
    }
    for (std::size_t k = 0; k < table.size(); ++k)
      table[k].param_types =
          std::span<const TypeSet>(pool).subspan(first_type[k], table[k].params.size());
  }

  static std::string count_params(const SignatureInfo& s) {
    return s.params.size() == 1 ? std::string("1 parameter")
                                : fmt::format("{} parameters", s.params.size());
  }

  void declare_functions() {
    declare_signatures(d_.functions, t_.functions_, t_.function_param_types_, t_.function_index_,
                       DiagId::DuplicateFunction, "function");
    if (!diags_) return;
    for (const auto& f : d_.functions) {
      if (!f.type || f.type->key() == "number") continue;
      if (!t_.find_type(f.type->key())) report_unknown_type(t_, *f.type, *diags_, suggest_);
    }
  }

  void declare_attributes() {
    std::vector<std::string_view> kinds;
    for (auto k : descriptor::all_kinds()) kinds.push_back(descriptor::kind_name(k));
    t_.attributes_.reserve(d_.attributes.size());
    for (const auto& decl : d_.attributes) {
      AttributeInfo info;
      info.decl = &decl;
      auto types =
          resolve_typed_list(t_, decl.params, diags_, &suggest_, DiagId::DuplicateParameterName,
                             {"parameter", "attribute", decl.name.text()});
      if (decl.params.size() == 1) {
        info.types = std::move(types[0]);
      } else {
        info.types = {kUnresolvedType};
        if (diags_)
          diags_
              ->report(DiagId::MalformedAttribute, decl.range,
                       fmt::format("attribute '{}' has {} parameters; an attribute belongs to "
                                   "exactly one object",
                                   decl.name.text(), decl.params.size()))
              .note("write it as (NAME ?x - TYPE) - KIND, e.g. (axis ?o - graspable) - line");
      }
      descriptor::AttributeKind kind{};
      if (descriptor::parse_kind(decl.kind.key(), kind)) {
        info.kind = kind;
      } else if (diags_) {
        const SourceRange where = decl.kind.range.valid() ? decl.kind.range : decl.range;
        auto& d =
            diags_->report(DiagId::UnknownAttributeKind, where,
                           decl.kind.text().empty()
                               ? fmt::format("attribute '{}' has no kind", decl.name.text())
                               : fmt::format("unknown attribute kind '{}'{}", decl.kind.text(),
                                             suggest_.did_you_mean(decl.kind.key(), kinds)));
        d.note("the kinds are point, line, plane and frame: (NAME ?x - TYPE) - KIND");
      }
      t_.attributes_.push_back(std::move(info));
    }
    // Index after the vector is complete so that the pointers stay valid.
    t_.attribute_index_.reserve(t_.attributes_.size());
    for (const auto& a : t_.attributes_) {
      auto [group, inserted] = t_.attribute_index_.emplace(
          a.decl->name.key(), static_cast<std::uint32_t>(t_.attribute_groups_.size()));
      if (inserted) t_.attribute_groups_.emplace_back();
      auto& same_name = t_.attribute_groups_[group];
      if (diags_) {
        for (const AttributeInfo* earlier : same_name) {
          if (!overlap(earlier->types, a.types)) continue;
          diags_
              ->report(DiagId::DuplicateAttribute, a.decl->name.range,
                       fmt::format("attribute '{}' is declared twice for {}", a.decl->name.text(),
                                   t_.describe(a.types)))
              .note(fmt::format("first declared here for {}", t_.describe(earlier->types)),
                    earlier->decl->name.range);
          break;
        }
      }
      same_name.push_back(&a);
    }
  }

  // Two declarations clash when one type is the other or descends from it: a value of the
  // subtype would have two attributes of that name.
  bool overlap(const TypeSet& a, const TypeSet& b) const {
    for (TypeId x : a)
      for (TypeId y : b) {
        if (x == kUnresolvedType || y == kUnresolvedType) continue;
        if (t_.types_[x].unresolved_ancestry || t_.types_[y].unresolved_ancestry) continue;
        if (t_.is_subtype(x, y) || t_.is_subtype(y, x)) return true;
      }
    return false;
  }

  DomainModel& t_;
  const syntax::Domain& d_;
  diag::DiagnosticEngine* diags_;
  Suggester suggest_;  // only type and kind names: the other tables are still being built
  std::vector<std::vector<const TypedName*>> entries_;  // per type (index = TypeId - 1)
  std::vector<std::string_view> declared_type_names_;   // the types not implicit, for typos
};

DomainModel DomainModel::build(const syntax::Domain& domain, diag::DiagnosticEngine* diags) {
  DomainModel tables = build_declarations(domain, diags);
  tables.index_actions(diags);
  return tables;
}

namespace {
std::atomic<std::size_t> g_models_built{0};
}  // namespace

std::size_t DomainModel::models_built() { return g_models_built.load(); }

DomainModel DomainModel::build_declarations(const syntax::Domain& domain,
                                            diag::DiagnosticEngine* diags) {
  g_models_built.fetch_add(1, std::memory_order_relaxed);
  DomainModel tables;
  Builder(tables, domain, diags).run();
  return tables;
}

namespace {

// A descriptor by lower-case name (a Name's key): the registry's names are lower-case, so an
// exact compare does what descriptor::find_descriptor's case-insensitive one does, without
// folding both sides byte by byte for each of the registry's entries (once per call and
// precondition atom of a large domain).
const descriptor::DescriptorInfo* find_descriptor_key(std::string_view key) {
  for (const auto& d : descriptor::all_descriptors())
    if (d.name == key) return &d;
  return nullptr;
}

// The object of a call: `?x` names a parameter (the first of that name; sema reports
// repeats), a bare name a constant.
std::optional<CallObject> call_object(const DomainModel& model, const syntax::Action& action,
                                      bool variable, std::string_view key) {
  if (variable) {
    for (std::uint32_t i = 0; i < action.params.size(); ++i)
      if (action.params[i].name.key() == key) return CallObject{CallObject::Kind::kParameter, i};
    return std::nullopt;
  }
  const ConstantInfo* c = model.find_constant(key);
  if (!c) return std::nullopt;
  return CallObject{CallObject::Kind::kConstant,
                    static_cast<std::uint32_t>(c - model.constants().data())};
}

std::vector<DescriptorCallInfo> resolve_motion(const DomainModel& model,
                                               const syntax::Action& action) {
  std::vector<DescriptorCallInfo> out;
  if (!action.motion) return out;
  out.reserve(action.motion->calls.size());  // one allocation per action, not one per doubling
  using Kind = syntax::MotionArg::Kind;
  for (const auto& call : action.motion->calls) {
    const auto* d = find_descriptor_key(call.descriptor.key());
    if (!d || call.args.size() < 2 || call.args[0].kind == Kind::kNumber ||
        call.args[1].kind != Kind::kName)
      continue;
    auto object =
        call_object(model, action, call.args[0].kind == Kind::kVariable, call.args[0].name.key());
    if (!object) continue;
    DescriptorCallInfo info;
    info.descriptor = d;
    info.object = *object;
    info.attribute = call.args[1].name.key();
    info.weight = call.weight;
    info.complete = call.args.size() == static_cast<std::size_t>(descriptor::arity(*d));
    if (info.complete && d->takes_number) {
      info.complete = call.args[2].kind == Kind::kNumber;
      info.number = call.args[2].number;
    }
    info.range = call.range;
    out.push_back(info);
  }
  return out;
}

// Geometric preconditions anywhere in the precondition, `(reachable ?c top)`: an atom whose
// head is a descriptor and no declared predicate.
void resolve_gates(const DomainModel& model, const syntax::Action& action, const syntax::Formula& f,
                   std::vector<DescriptorCallInfo>& out) {
  using Kind = syntax::Term::Kind;
  // The shape first, the predicate table last: most atoms are predicates with ?variable
  // arguments, and a hash lookup per precondition atom was a sixth of a large domain's
  // action index.
  if (f.kind == syntax::FormulaKind::kAtom && f.args.size() == 2 && f.args[1].kind == Kind::kName &&
      (f.args[0].kind == Kind::kVariable || f.args[0].kind == Kind::kName) &&
      !model.find_predicate(f.head.key())) {
    const auto* d = find_descriptor_key(f.head.key());
    auto object =
        d ? call_object(model, action, f.args[0].kind == Kind::kVariable, f.args[0].name.key())
          : std::nullopt;
    if (object) {
      DescriptorCallInfo info;
      info.descriptor = d;
      info.object = *object;
      info.attribute = f.args[1].name.key();
      info.complete = descriptor::arity(*d) == 2;
      info.range = f.range;
      out.push_back(info);
    }
  }
  for (const auto* c : f.children) resolve_gates(model, action, *c, out);
}

// Marks the predicates an effect changes; the condition of a `when` is only read.
void mark_changed(const syntax::Formula& f, const DomainModel& model,
                  std::vector<SignatureInfo>& predicates) {
  if (f.kind == syntax::FormulaKind::kAtom)
    if (const SignatureInfo* p = model.find_predicate(f.head.key()))
      predicates[model.predicate_index(p)].fluent = true;
  if (f.kind == syntax::FormulaKind::kWhen) {
    if (f.children.size() == 2) mark_changed(*f.children[1], model, predicates);
    return;
  }
  for (const auto* c : f.children) mark_changed(*c, model, predicates);
}

}  // namespace

void DomainModel::index_actions(diag::DiagnosticEngine* diags) {
  const auto& actions = domain_->actions;
  action_index_.reserve(actions.size());
  for (std::size_t k = 0; k < actions.size(); ++k) {
    const auto& a = actions[k];
    auto [first, inserted] = action_index_.emplace(a.name.key(), static_cast<std::uint32_t>(k));
    if (!inserted && diags)
      diags
          ->report(DiagId::DuplicateAction, a.name.range,
                   fmt::format("action '{}' is declared twice", a.name.text()))
          .note("first declared here", actions[first].name.range);
  }
  motion_calls_.reserve(actions.size());
  gates_.reserve(actions.size());
  for (std::size_t k = motion_calls_.size(); k < actions.size(); ++k) resolve_action(actions[k]);
  for (auto& p : predicates_) p.fluent = p.fluent || p.derived;
}

void DomainModel::resolve_action(const syntax::Action& action) {
  motion_calls_.push_back(resolve_motion(*this, action));
  gates_.emplace_back();
  if (action.precondition) resolve_gates(*this, action, *action.precondition, gates_.back());
  if (action.effect) mark_changed(*action.effect, *this, predicates_);
}

}  // namespace mdesc::sema
