#include "mdesc/world/symbols.hpp"

#include <algorithm>
#include <cctype>
#include <functional>

#include "mdesc/diag/suggest.hpp"

namespace mdesc::world {

std::string closest_name(std::string_view word, const std::vector<std::string>& candidates) {
  return diag::closest_match(word, candidates).value_or(std::string());
}

DomainSymbols::DomainSymbols(const syntax::Domain& domain) : domain_(&domain) {
  types_.push_back({"object", {}, {}});
  type_index_["object"] = kObjectType;
  // Two passes so that a type may be used as a parent before its own line.
  for (const auto& t : domain.types) intern_type(t.name, true);
  for (const auto& t : domain.types) {
    const TypeId id = type_index_.at(std::string(t.name.key()));
    if (id == kObjectType) continue;
    for (const auto& parent : t.types) {
      const TypeId p = intern_type(parent, false);
      auto& parents = types_[id].parents;
      if (p != id && std::find(parents.begin(), parents.end(), p) == parents.end())
        parents.push_back(p);
    }
  }
  for (TypeId t = 1; t < types_.size(); ++t)
    if (types_[t].parents.empty()) types_[t].parents.push_back(kObjectType);

  // Transitive closure by depth-first search; `visited` cuts cycles (sema reports them).
  ancestors_.assign(types_.size(), std::vector<bool>(types_.size(), false));
  for (TypeId t = 0; t < types_.size(); ++t) {
    std::vector<TypeId> stack{t};
    while (!stack.empty()) {
      const TypeId u = stack.back();
      stack.pop_back();
      if (ancestors_[t][u]) continue;
      ancestors_[t][u] = true;
      for (TypeId p : types_[u].parents) stack.push_back(p);
    }
    ancestors_[t][kObjectType] = true;
  }

  for (const auto& p : domain.predicates) {
    if (predicate_index_.count(std::string(p.name.key()))) continue;  // duplicates: sema's business
    PredicateInfo info{std::string(p.name.text()), {}, false, false, p.range};
    for (const auto& param : p.params) info.params.push_back(resolve(param));
    predicate_index_[std::string(p.name.key())] = predicates_.size();
    predicates_.push_back(std::move(info));
  }
  for (const auto& d : domain.derived) {
    auto it = predicate_index_.find(std::string(d.head.name.key()));
    if (it == predicate_index_.end()) {
      PredicateInfo info{std::string(d.head.name.text()), {}, true, false, d.head.range};
      for (const auto& param : d.head.params) info.params.push_back(resolve(param));
      predicate_index_[std::string(d.head.name.key())] = predicates_.size();
      predicates_.push_back(std::move(info));
    } else {
      predicates_[it->second].derived = true;
    }
  }
  for (const auto& c : domain.constants) {
    if (constant_index_.count(std::string(c.name.key()))) continue;
    constant_index_[std::string(c.name.key())] = constants_.size();
    constants_.push_back({std::string(c.name.text()), resolve(c), c.name.range});
  }
  for (const auto& a : domain.attributes) {
    if (attribute_index_.count(std::string(a.name.key()))) continue;
    AttributeInfo info{
        std::string(a.name.text()), {kObjectType}, descriptor::AttributeKind::kPoint, a.range};
    if (!a.params.empty()) info.owner = resolve(a.params[0]);
    descriptor::parse_kind(a.kind.key(), info.kind);
    attribute_index_[std::string(a.name.key())] = attributes_.size();
    attributes_.push_back(std::move(info));
  }
  for (const auto& f : domain.functions) functions_.emplace_back(f.name.key());
  mark_fluents();
  collect_needs();
}

TypeId DomainSymbols::intern_type(const syntax::Name& name, bool declared) {
  auto it = type_index_.find(std::string(name.key()));
  if (it != type_index_.end()) {
    if (declared && !types_[it->second].range.valid()) types_[it->second].range = name.range;
    return it->second;
  }
  const auto id = static_cast<TypeId>(types_.size());
  types_.push_back({std::string(name.text()), {}, declared ? name.range : source::SourceRange{}});
  type_index_[std::string(name.key())] = id;
  return id;
}

std::optional<TypeId> DomainSymbols::find_type(std::string_view name) const {
  auto it = type_index_.find(lower(name));
  if (it == type_index_.end()) return std::nullopt;
  return it->second;
}

bool DomainSymbols::is_subtype(TypeId sub, TypeId super) const { return ancestors_[sub][super]; }

bool DomainSymbols::fits(TypeId t, const TypeUnion& u) const {
  return std::any_of(u.begin(), u.end(), [&](TypeId x) { return is_subtype(t, x); });
}

bool DomainSymbols::fits(const TypeUnion& t, const TypeUnion& u) const {
  return std::any_of(t.begin(), t.end(), [&](TypeId x) { return fits(x, u); });
}

std::vector<std::string> DomainSymbols::type_names() const {
  std::vector<std::string> names;
  for (const auto& t : types_) names.push_back(t.name);
  return names;
}

std::string DomainSymbols::spell(const TypeUnion& u) const {
  if (u.size() == 1) return types_[u[0]].name;
  std::string s = "(either";
  for (TypeId t : u) s += " " + types_[t].name;
  return s + ")";
}

TypeUnion DomainSymbols::resolve(const syntax::TypedName& t) const {
  TypeUnion u;
  for (const auto& name : t.types) {
    auto it = type_index_.find(std::string(name.key()));
    const TypeId id = it == type_index_.end() ? kObjectType : it->second;
    if (std::find(u.begin(), u.end(), id) == u.end()) u.push_back(id);
  }
  if (u.empty()) u.push_back(kObjectType);
  return u;
}

const PredicateInfo* DomainSymbols::find_predicate(std::string_view name) const {
  auto it = predicate_index_.find(lower(name));
  return it == predicate_index_.end() ? nullptr : &predicates_[it->second];
}

const ConstantInfo* DomainSymbols::find_constant(std::string_view name) const {
  auto it = constant_index_.find(lower(name));
  return it == constant_index_.end() ? nullptr : &constants_[it->second];
}

const AttributeInfo* DomainSymbols::find_attribute(std::string_view name) const {
  auto it = attribute_index_.find(lower(name));
  return it == attribute_index_.end() ? nullptr : &attributes_[it->second];
}

std::vector<const AttributeInfo*> DomainSymbols::attributes_of(TypeId t) const {
  std::vector<const AttributeInfo*> out;
  for (const auto& a : attributes_)
    if (fits(t, a.owner)) out.push_back(&a);
  return out;
}

bool DomainSymbols::is_function(std::string_view name) const {
  const std::string key = lower(name);
  return std::find(functions_.begin(), functions_.end(), key) != functions_.end();
}

void DomainSymbols::mark_fluents() {
  std::function<void(const syntax::Formula&)> walk = [&](const syntax::Formula& f) {
    if (f.kind == syntax::FormulaKind::kAtom) {
      auto it = predicate_index_.find(std::string(f.head.key()));
      if (it != predicate_index_.end()) predicates_[it->second].fluent = true;
    }
    if (f.kind == syntax::FormulaKind::kWhen) {  // the condition is read, not changed
      if (f.children.size() == 2) walk(*f.children[1]);
      return;
    }
    for (const auto& c : f.children) walk(*c);
  };
  for (const auto& a : domain_->actions)
    if (a.effect) walk(*a.effect);
  for (auto& p : predicates_) p.fluent = p.fluent || p.derived;
}

void DomainSymbols::collect_needs() {
  const auto& actions = domain_->actions;
  for (std::uint32_t a = 0; a < actions.size(); ++a) {
    const auto& action = actions[a];
    auto parameter_of = [&](std::string_view key) -> std::optional<std::uint32_t> {
      for (std::uint32_t i = 0; i < action.params.size(); ++i)
        if (action.params[i].name.key() == key) return i;
      return std::nullopt;
    };
    // Geometric preconditions: (reachable ?c top) where `reachable` is no declared predicate.
    std::function<void(const syntax::Formula&)> walk = [&](const syntax::Formula& f) {
      if (f.kind == syntax::FormulaKind::kAtom && !find_predicate(f.head.key())) {
        const auto* d = descriptor::find_descriptor(f.head.key());
        if (d && f.args.size() == 2 && f.args[0].kind == syntax::Term::Kind::kVariable &&
            f.args[1].kind == syntax::Term::Kind::kName) {
          if (auto p = parameter_of(f.args[0].name.key()))
            needs_.push_back({a, *p, std::string(f.args[1].name.key()), d->name, f.range});
        }
      }
      for (const auto& c : f.children) walk(*c);
    };
    if (action.precondition) walk(*action.precondition);
    if (!action.motion) continue;
    for (const auto& call : action.motion->calls) {
      const auto* d = descriptor::find_descriptor(call.descriptor.key());
      if (!d || call.args.size() < 2) continue;
      if (call.args[0].kind != syntax::MotionArg::Kind::kVariable ||
          call.args[1].kind != syntax::MotionArg::Kind::kName)
        continue;
      if (auto p = parameter_of(call.args[0].name.key()))
        needs_.push_back({a, *p, std::string(call.args[1].name.key()), d->name, call.range});
    }
  }
}

}  // namespace mdesc::world
