#pragma once
// A domain's declarations as lookup tables: types (with the hierarchy closed transitively),
// predicates, constants, attributes and the descriptor needs of each action. Built once per
// domain from the AST; world validation and the grounder both read it.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "mdesc/descriptor/registry.hpp"
#include "mdesc/source/ascii.hpp"
#include "mdesc/source/source.hpp"
#include "mdesc/syntax/ast.hpp"

namespace mdesc::world {

using TypeId = std::uint32_t;
/// The implicit root type `object`; every type descends from it.
inline constexpr TypeId kObjectType = 0;

/// A set of types, read as a union: `(either cup bottle)`. Empty never occurs (untyped = object).
using TypeUnion = std::vector<TypeId>;

struct TypeInfo {
  std::string name;             ///< as first written
  std::vector<TypeId> parents;  ///< direct parents (several with `- (either a b)`)
  source::SourceRange range;    ///< the declaration; invalid for implicit types
};

struct PredicateInfo {
  std::string name;
  std::vector<TypeUnion> params;
  bool derived = false;  ///< declared by a :derived rule (not only in :predicates)
  bool fluent = false;   ///< changed by some effect, or derived; otherwise static
  source::SourceRange range;
};

struct ConstantInfo {
  std::string name;
  TypeUnion types;
  source::SourceRange range;
};

struct AttributeInfo {
  std::string name;
  TypeUnion owner;  ///< the types the attribute is declared on
  descriptor::AttributeKind kind = descriptor::AttributeKind::kPoint;
  source::SourceRange range;
};

/// One attribute an action needs from the object bound to one of its parameters, because of a
/// descriptor call in `:motion` or a geometric precondition such as `(reachable ?c top)`.
struct AttributeNeed {
  std::uint32_t action = 0;     ///< index into Domain::actions
  std::uint32_t parameter = 0;  ///< index into the action's parameters
  std::string attribute;        ///< lower-cased attribute name
  std::string_view descriptor;  ///< e.g. "perpendicular-to"
  source::SourceRange range;    ///< the call
};

/// Lower-cases ASCII (PDDL names are case-insensitive).
using source::lower;

/// The nearest of `candidates` to `word` (diag::closest_match), or empty if none is close.
std::string closest_name(std::string_view word, const std::vector<std::string>& candidates);

class DomainSymbols {
 public:
  /// Builds the tables. Tolerates what sema reports (unknown parents become implicit types,
  /// cycles are cut), so that it can run on any parsed domain.
  explicit DomainSymbols(const syntax::Domain& domain);

  const syntax::Domain& domain() const { return *domain_; }

  // ---- types
  std::size_t type_count() const { return types_.size(); }
  const TypeInfo& type(TypeId id) const { return types_[id]; }
  std::optional<TypeId> find_type(std::string_view name) const;
  /// Reflexive and transitive: is_subtype(cup, graspable), is_subtype(t, object).
  bool is_subtype(TypeId sub, TypeId super) const;
  /// Whether an object of type `t` may stand where `u` is expected.
  bool fits(TypeId t, const TypeUnion& u) const;
  bool fits(const TypeUnion& t, const TypeUnion& u) const;
  std::vector<std::string> type_names() const;
  /// "cup" or "(either cup bottle)".
  std::string spell(const TypeUnion& u) const;
  /// Resolves the types of a typed name; unknown type names become `object`.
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

  /// Every attribute each action needs, in action then call order.
  const std::vector<AttributeNeed>& attribute_needs() const { return needs_; }

 private:
  TypeId intern_type(const syntax::Name& name, bool declared);
  void collect_needs();
  void mark_fluents();

  const syntax::Domain* domain_;
  std::vector<TypeInfo> types_;
  std::unordered_map<std::string, TypeId> type_index_;
  std::vector<std::vector<bool>> ancestors_;  // ancestors_[t][u]: t is a subtype of u
  std::vector<PredicateInfo> predicates_;
  std::unordered_map<std::string, std::size_t> predicate_index_;
  std::vector<ConstantInfo> constants_;
  std::unordered_map<std::string, std::size_t> constant_index_;
  std::vector<AttributeInfo> attributes_;
  std::unordered_map<std::string, std::size_t> attribute_index_;
  std::vector<std::string> functions_;
  std::vector<AttributeNeed> needs_;
};

}  // namespace mdesc::world
