#include "mdesc/world/symbols.hpp"

#include <algorithm>

#include "mdesc/diag/suggest.hpp"
#include "mdesc/sema/type_spelling.hpp"

namespace mdesc::world {

std::string closest_name(std::string_view word, const std::vector<std::string>& candidates) {
  return diag::closest_match(word, candidates).value_or(std::string());
}

DomainSymbols::DomainSymbols(const sema::DomainModel& model) : model_(&model) { present(); }

DomainSymbols::DomainSymbols(const syntax::Domain& domain)
    : owned_model_(
          std::make_unique<const sema::DomainModel>(sema::DomainModel::build(domain, nullptr))),
      model_(owned_model_.get()) {
  present();
}

void DomainSymbols::present() {
  const sema::DomainModel& m = *model_;
  predicates_.reserve(m.predicates().size());
  for (const sema::SignatureInfo& p : m.predicates()) {
    PredicateInfo info{std::string(p.name->text()), {}, p.derived, p.fluent, p.range};
    info.params.reserve(p.param_types.size());
    for (const sema::TypeSet& t : p.param_types) info.params.push_back(to_union(t));
    predicates_.push_back(std::move(info));
  }
  constants_.reserve(m.constants().size());
  for (const sema::ConstantInfo& c : m.constants())
    constants_.push_back({std::string(c.decl->name.text()), to_union(c.types), c.decl->name.range});
  // The model keeps each declaration; a world names an attribute only, so one entry per name
  // stands for all of them: declared on the union of their types.
  for (const sema::AttributeInfo& a : m.attributes()) {
    const auto same_name = m.attributes_named(a.decl->name.key());
    attribute_entry_.push_back(static_cast<std::uint32_t>(attributes_.size()));
    if (same_name.front() != &a) {
      attribute_entry_.back() = attribute_entry_[m.attribute_index(same_name.front())];
      continue;
    }
    AttributeInfo info{std::string(a.decl->name.text()),
                       {},
                       a.kind.value_or(descriptor::AttributeKind::kPoint),
                       a.decl->range};
    for (const sema::AttributeInfo* d : same_name)
      for (TypeId t : to_union(d->types))
        if (std::find(info.owner.begin(), info.owner.end(), t) == info.owner.end())
          info.owner.push_back(t);
    attributes_.push_back(std::move(info));
  }
}

std::vector<AttributeNeed> DomainSymbols::attribute_needs() const {
  // What each action needs comes from the calls the model resolved; a constant's attributes
  // are the world's to check against the constant itself, not an action's.
  std::vector<AttributeNeed> needs;
  const auto& actions = domain().actions;
  for (std::uint32_t a = 0; a < actions.size(); ++a) {
    auto add = [&](const sema::DescriptorCallInfo& call) {
      if (call.object.kind != sema::CallObject::Kind::kParameter) return;
      needs.push_back({a, call.object.index, call.attribute, call.descriptor->name, call.range});
    };
    for (const auto& call : model_->geometric_preconditions(a)) add(call);
    for (const auto& call : model_->motion_calls(a)) add(call);
  }
  return needs;
}

TypeUnion DomainSymbols::to_union(const sema::TypeSet& types) const {
  TypeUnion u;
  for (TypeId t : types)
    if (std::find(u.begin(), u.end(), t) == u.end()) u.push_back(t);
  if (u.empty()) u.push_back(kObjectType);
  return u;
}

std::string_view DomainSymbols::type_spelling(TypeId t) const {
  if (t == kUnresolvedType) return model_->type_name(t);
  const sema::TypeInfo& info = model_->type(t);
  return info.decl ? info.decl->text() : info.name;
}

std::optional<TypeId> DomainSymbols::find_type(std::string_view name) const {
  return model_->find_type(lower(name));
}

bool DomainSymbols::fits(TypeId t, const TypeUnion& u) const {
  return std::any_of(u.begin(), u.end(), [&](TypeId x) { return is_subtype(t, x); });
}

bool DomainSymbols::fits(const TypeUnion& t, const TypeUnion& u) const {
  return std::any_of(t.begin(), t.end(), [&](TypeId x) { return fits(x, u); });
}

std::vector<std::string> DomainSymbols::type_names() const {
  std::vector<std::string> names;
  names.reserve(type_count());
  for (TypeId t = 0; t < type_count(); ++t) names.emplace_back(type_spelling(t));
  return names;
}

std::string DomainSymbols::spell(const TypeUnion& u) const {
  return sema::spell_types(u, [&](TypeId t) { return type_spelling(t); });
}

TypeUnion DomainSymbols::resolve(const syntax::TypedName& t) const {
  return to_union(model_->resolve(t));
}

const PredicateInfo* DomainSymbols::find_predicate(std::string_view name) const {
  const sema::SignatureInfo* p = model_->find_predicate(lower(name));
  return p ? &predicates_[model_->predicate_index(p)] : nullptr;
}

const ConstantInfo* DomainSymbols::find_constant(std::string_view name) const {
  const sema::ConstantInfo* c = model_->find_constant(lower(name));
  return c ? &constants_[static_cast<std::size_t>(c - model_->constants().data())] : nullptr;
}

const AttributeInfo* DomainSymbols::find_attribute(std::string_view name) const {
  const auto same_name = model_->attributes_named(lower(name));
  if (same_name.empty()) return nullptr;
  return &attributes_[attribute_entry_[model_->attribute_index(same_name.front())]];
}

std::vector<const AttributeInfo*> DomainSymbols::attributes_of(TypeId t) const {
  std::vector<const AttributeInfo*> out;
  for (const auto& a : attributes_)
    if (fits(t, a.owner)) out.push_back(&a);
  return out;
}

bool DomainSymbols::is_function(std::string_view name) const {
  return model_->find_function(lower(name)) != nullptr;
}

}  // namespace mdesc::world
