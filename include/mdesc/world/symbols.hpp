#pragma once
// The world's and the grounder's view of a domain's declarations: a thin layer over sema's
// DomainModel, the one table of types, constants, predicates, functions, attributes and the
// actions' descriptor calls. It resolves nothing itself; it only presents the model in the
// form world validation and the grounder read: names as written, type unions as vectors,
// one attribute entry per name (a world names an attribute without its owner type).
//
// Types follow the model's rule: a type name that names no type is kUnresolvedType, which
// fits everywhere; a parent that looks like a typo leaves its subtypes' ancestry unresolved.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "mdesc/descriptor/registry.hpp"
#include "mdesc/sema/domain_model.hpp"
#include "mdesc/source/ascii.hpp"
#include "mdesc/source/source.hpp"
#include "mdesc/syntax/ast.hpp"

namespace mdesc::world {

using sema::TypeId;
/// The implicit root type `object`; every type descends from it.
using sema::kObjectType;
/// A type that could not be resolved (sema has reported it): it fits everywhere.
using sema::kUnresolvedType;

/// A set of types, read as a union: `(either cup bottle)`. Empty never occurs (untyped = object).
using TypeUnion = std::vector<TypeId>;

struct PredicateInfo {
  std::string name;  ///< as first written
  std::vector<TypeUnion> params;
  bool derived = false;  ///< declared by a :derived rule (not only in :predicates)
  bool fluent = false;   ///< changed by some effect, or derived; otherwise static
  source::SourceRange range;
};

struct ConstantInfo {
  std::string name;  ///< as written
  TypeUnion types;
  source::SourceRange range;
};

/// Every declaration of one attribute name.
struct AttributeInfo {
  std::string name;  ///< as first written
  TypeUnion owner;   ///< the types it is declared on, over all its declarations
  descriptor::AttributeKind kind = descriptor::AttributeKind::kPoint;  ///< the first one's
  source::SourceRange range;                                           ///< the first one
};

/// One attribute an action needs from the object bound to one of its parameters, because of a
/// descriptor call in `:motion` or a geometric precondition such as `(reachable ?c top)`.
struct AttributeNeed {
  std::uint32_t action = 0;     ///< index into Domain::actions
  std::uint32_t parameter = 0;  ///< index into the action's parameters
  std::string_view attribute;   ///< lower-cased attribute name (held by the model)
  std::string_view descriptor;  ///< e.g. "perpendicular-to"
  source::SourceRange range;    ///< the call
};

/// Lower-cases ASCII (PDDL names are case-insensitive).
using source::lower;

/// The nearest of `candidates` to `word` (diag::closest_match), or empty if none is close.
std::string closest_name(std::string_view word, const std::vector<std::string>& candidates);

class DomainSymbols {
 public:
  /// A view of `model` (as sema checked the domain with it), which must outlive the view.
  explicit DomainSymbols(const sema::DomainModel& model);
  /// Builds the domain's model silently and owns it, for a caller that has not checked the
  /// domain (it tolerates whatever sema would report).
  explicit DomainSymbols(const syntax::Domain& domain);
  // The entries point into the model: moving the view would leave them behind an owned one.
  DomainSymbols(const DomainSymbols&) = delete;
  DomainSymbols& operator=(const DomainSymbols&) = delete;

  const syntax::Domain& domain() const { return model_->domain(); }
  /// The one table this view presents.
  const sema::DomainModel& model() const { return *model_; }

  // ---- types
  std::size_t type_count() const { return model_->type_count(); }
  std::optional<TypeId> find_type(std::string_view name) const;
  /// Reflexive and transitive: is_subtype(cup, graspable), is_subtype(t, object).
  bool is_subtype(TypeId sub, TypeId super) const { return model_->is_subtype(sub, super); }
  /// Whether an object of type `t` may stand where `u` is expected.
  bool fits(TypeId t, const TypeUnion& u) const;
  bool fits(const TypeUnion& t, const TypeUnion& u) const;
  /// The types as first written, for did-you-mean.
  std::vector<std::string> type_names() const;
  /// "cup" or "(either cup bottle)", as first written; "?" for an unresolved type.
  std::string spell(const TypeUnion& u) const;
  /// The types of a typed name, as the model resolves them.
  TypeUnion resolve(const syntax::TypedName& t) const;

  // ---- predicates, constants, attributes, functions
  const PredicateInfo* find_predicate(std::string_view name) const;
  const std::vector<PredicateInfo>& predicates() const { return predicates_; }
  const ConstantInfo* find_constant(std::string_view name) const;
  const std::vector<ConstantInfo>& constants() const { return constants_; }
  const AttributeInfo* find_attribute(std::string_view name) const;
  const std::vector<AttributeInfo>& attributes() const { return attributes_; }
  /// Attributes available on objects of type `t` (declared on `t` or one of its ancestors).
  std::vector<const AttributeInfo*> attributes_of(TypeId t) const;
  bool is_function(std::string_view name) const;

  /// Every attribute each action needs, in action order; within an action its geometric
  /// preconditions, then its :motion calls. Read from the model's resolved calls on each call,
  /// not kept: only a world's check asks, once, and lint of a domain alone never does.
  std::vector<AttributeNeed> attribute_needs() const;

 private:
  void present();
  std::string_view type_spelling(TypeId t) const;
  TypeUnion to_union(const sema::TypeSet& types) const;

  std::unique_ptr<const sema::DomainModel> owned_model_;  // only when built from a Domain
  const sema::DomainModel* model_;
  // The model's tables, presented; same order, so that a model index is an index here.
  std::vector<PredicateInfo> predicates_;
  std::vector<ConstantInfo> constants_;
  std::vector<AttributeInfo> attributes_;       // one per name, in first-declaration order
  std::vector<std::uint32_t> attribute_entry_;  // per model attribute: its entry here
};

}  // namespace mdesc::world
