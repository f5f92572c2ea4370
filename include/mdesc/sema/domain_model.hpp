#pragma once
// The resolved model of one domain's declarations: types (with `either` and the implicit
// `object`), constants, predicates, functions, attributes and actions, keyed by lower-case
// name (PDDL names are case-insensitive; syntax::Name::key() is the folded spelling). Built
// once per domain by sema; every later stage can ask "is a cup a graspable?" or "which
// attributes does a sponge have?" without walking the AST again.
//
// Unknown types: a parent that is never declared is a type of its own below `object`
// (`implicit`); one that looks like a typo of a declared type leaves its subtypes'
// ancestry unresolved (subtype of everything). A type name in a typed list that names no
// type resolves to kUnresolvedType, compatible with everything, so one error does not cascade.
//
// The model points into the AST (names, declarations): the Domain must outlive it.

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "mdesc/descriptor/registry.hpp"
#include "mdesc/diag/diagnostic.hpp"
#include "mdesc/sema/name_index.hpp"
#include "mdesc/syntax/ast.hpp"

namespace mdesc::sema {

using source::SourceRange;
using TypeId = std::uint32_t;
/// The implicit root type every type descends from.
inline constexpr TypeId kObjectType = 0;
/// Stands for a type that could not be resolved (already diagnosed): it is compatible with
/// everything, so that one unknown type does not cascade into mismatch errors.
inline constexpr TypeId kUnresolvedType = 0xffffffffu;

/// The alternatives of a typed name: one type, or several for `(either a b)`. Holds up to two
/// inline, so that the common single type costs no allocation. 16 bytes (a 3 MB domain has
/// about 60k of them in its tables): the inline ids share their room with the pointer to the
/// heap copy that holds all of them once there are more than two.
class TypeSet {
 public:
  TypeSet() = default;
  TypeSet(std::initializer_list<TypeId> ids) {
    for (TypeId t : ids) push_back(t);
  }
  TypeSet(const TypeSet& other) { *this = other; }
  TypeSet(TypeSet&& other) noexcept
      : room_(other.room_), size_(other.size_), capacity_(other.capacity_) {
    other.size_ = 0;
    other.capacity_ = kInline;
  }
  TypeSet& operator=(const TypeSet& other) {
    if (this == &other) return *this;
    clear();
    for (TypeId t : other) push_back(t);
    return *this;
  }
  TypeSet& operator=(TypeSet&& other) noexcept {
    if (this == &other) return *this;
    release();
    room_ = other.room_;
    size_ = other.size_;
    capacity_ = other.capacity_;
    other.size_ = 0;
    other.capacity_ = kInline;
    return *this;
  }
  ~TypeSet() { release(); }

  void push_back(TypeId t) {
    if (size_ == capacity_) grow();
    data()[size_++] = t;
  }
  const TypeId* begin() const { return on_heap() ? room_.heap : room_.inline_ids; }
  const TypeId* end() const { return begin() + size_; }
  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  TypeId operator[](std::size_t i) const { return begin()[i]; }
  bool contains(TypeId t) const { return std::find(begin(), end(), t) != end(); }

 private:
  static constexpr std::uint32_t kInline = 2;
  bool on_heap() const { return capacity_ > kInline; }
  TypeId* data() { return on_heap() ? room_.heap : room_.inline_ids; }
  void grow() {
    const std::uint32_t capacity = capacity_ * 2;
    auto* heap = new TypeId[capacity];
    std::copy(begin(), end(), heap);
    release();
    room_.heap = heap;
    capacity_ = capacity;
  }
  void release() {
    if (on_heap()) delete[] room_.heap;
    capacity_ = kInline;
  }
  void clear() {
    release();
    size_ = 0;
  }
  union Room {
    TypeId inline_ids[kInline];
    TypeId* heap;
  } room_{};
  std::uint32_t size_ = 0;
  std::uint32_t capacity_ = kInline;  ///< more than kInline: the ids are on the heap
};
static_assert(sizeof(TypeSet) == 16);

struct TypeInfo {
  std::string_view name;               ///< lower-case
  const syntax::Name* decl = nullptr;  ///< first declaration; null for `object`
  std::vector<TypeId> parents;       ///< direct parents (several with `either`); `object` has none
  bool unresolved_ancestry = false;  ///< a parent was a typo or part of a cycle
  bool implicit = false;  ///< never declared, only used as a parent (`decl` is that first use)
};

struct ConstantInfo {
  const syntax::TypedName* decl = nullptr;
  TypeSet types;
};

/// A predicate or function signature.
struct SignatureInfo {
  const syntax::Name* name = nullptr;
  std::span<const syntax::TypedName> params;
  std::span<const TypeSet> param_types;  ///< into the tables' pool, one per parameter
  SourceRange range;                     ///< the whole declaration
  bool derived = false;
  /// Some action's effect changes it, or it is derived: the grounder cannot fold it into a
  /// static fact. Known once the actions are indexed.
  bool fluent = false;
};

struct AttributeInfo {
  const syntax::AttributeDecl* decl = nullptr;
  TypeSet types;                                  ///< the type(s) of its one parameter
  std::optional<descriptor::AttributeKind> kind;  ///< nullopt when the kind was not valid
};

/// The object argument of a resolved descriptor call: a parameter of the action, or a constant.
struct CallObject {
  enum class Kind : std::uint8_t { kParameter, kConstant };
  Kind kind = Kind::kParameter;
  std::uint32_t index = 0;  ///< into the action's parameters, or into constants()
  friend bool operator==(const CallObject&, const CallObject&) = default;
};

/// A descriptor call of an action resolved against the declarations: a `:motion` call, or a
/// geometric precondition such as `(reachable ?c top)`. World validation (the attributes an
/// action needs) and grounding (the motion of each schema) read these, so that a call is
/// resolved from the syntax tree once. Only calls of a known descriptor whose object names a
/// parameter or a constant and whose second argument is a name are kept; the check reports
/// the others.
struct DescriptorCallInfo {
  const descriptor::DescriptorInfo* descriptor = nullptr;
  CallObject object;
  std::string_view attribute;  ///< lower-case name of the attribute argument
  double weight = 1.0;
  double number = 0.0;  ///< the trailing number, for a descriptor that takes one
  /// Exactly the descriptor's arguments, with a number where it takes one: a call that can be
  /// costed. An incomplete one still says which attribute the action needs.
  bool complete = false;
  SourceRange range;  ///< the call
};

/// The model of one domain. Build with `DomainModel::build`.
class DomainModel {
 public:
  /// Builds the tables. With `diags`, also reports the declaration checks (duplicates, unknown
  /// parent types, type cycles, unknown types in declarations, attribute kinds); pass null to
  /// build silently (e.g. when a problem is checked against an already checked domain).
  static DomainModel build(const syntax::Domain& domain, diag::DiagnosticEngine* diags);
  // Movable, not copyable: signatures view the tables' own pools of parameter types.
  DomainModel() = default;
  DomainModel(DomainModel&&) noexcept = default;
  DomainModel& operator=(DomainModel&&) noexcept = default;
  DomainModel(const DomainModel&) = delete;
  DomainModel& operator=(const DomainModel&) = delete;
  /// `build` in two steps, for a check that starts while the parser is still reading
  /// actions: everything but the actions (which the tables then do not read), then the
  /// action index (with its duplicate-action check), the actions' descriptor calls and the
  /// predicates' fluent flags once every action is parsed.
  static DomainModel build_declarations(const syntax::Domain& domain,
                                        diag::DiagnosticEngine* diags);
  void index_actions(diag::DiagnosticEngine* diags);
  /// What index_actions reads from one action (its calls, geometric preconditions and the
  /// predicates its effect changes), for the actions in order: the check beside the parser
  /// does it as it checks each one, as that was an eighth of a 3 MB domain's lint, all after
  /// the parse; index_actions then resolves only the rest.
  void resolve_action(const syntax::Action& action);
  /// How many models this process has built (build or build_declarations, on any thread):
  /// resolving a domain is the costly part of a check, and a pipeline resolves each domain
  /// once and hands the model on; tests hold the pipelines to that.
  static std::size_t models_built();

  const syntax::Domain& domain() const { return *domain_; }

  // ---- types
  std::optional<TypeId> find_type(std::string_view key) const;
  const TypeInfo& type(TypeId id) const { return types_[id]; }
  std::size_t type_count() const { return types_.size(); }
  /// Name for messages; "?" for kUnresolvedType.
  std::string_view type_name(TypeId id) const;
  /// True when `sub` is `super` or descends from it. Unresolved types are subtypes of everything.
  bool is_subtype(TypeId sub, TypeId super) const;
  /// True when a value of one of `actual` may be one of `expected`: some pair is related by
  /// subtyping in either direction. False only when the two can never overlap.
  bool compatible(const TypeSet& actual, const TypeSet& expected) const;
  /// True when every alternative of `actual` is a subtype of some alternative of `expected`.
  bool subsumed(const TypeSet& actual, const TypeSet& expected) const;
  /// Resolves the written types of a typed name (empty: `object`); unknown names become
  /// kUnresolvedType. Does not report.
  TypeSet resolve(const syntax::TypedName& typed) const;
  /// "sponge" or "(either cup bottle)".
  std::string describe(const TypeSet& types) const;

  // ---- constants, predicates, functions
  const ConstantInfo* find_constant(std::string_view key) const;
  const SignatureInfo* find_predicate(std::string_view key) const;
  const SignatureInfo* find_function(std::string_view key) const;
  std::span<const SignatureInfo> predicates() const { return predicates_; }
  std::size_t predicate_index(const SignatureInfo* p) const {
    return static_cast<std::size_t>(p - predicates_.data());
  }
  std::span<const ConstantInfo> constants() const { return constants_; }

  // ---- attributes
  /// The declaration of attribute `key` that applies to a value of type `type` (declared for
  /// it or a supertype); null if none.
  const AttributeInfo* find_attribute(std::string_view key, TypeId type) const;
  /// Every declaration named `key` (possibly for several unrelated types).
  std::span<const AttributeInfo* const> attributes_named(std::string_view key) const;
  /// Every attribute available on `type`, in declaration order.
  std::vector<const AttributeInfo*> attributes_of(TypeId type) const;
  std::span<const AttributeInfo> attributes() const { return attributes_; }
  std::size_t attribute_index(const AttributeInfo* a) const {
    return static_cast<std::size_t>(a - attributes_.data());
  }

  // ---- actions
  const syntax::Action* find_action(std::string_view key) const;
  /// The resolved `:motion` calls of domain().actions[action], in order.
  std::span<const DescriptorCallInfo> motion_calls(std::size_t action) const {
    return action < motion_calls_.size()
               ? std::span<const DescriptorCallInfo>(motion_calls_[action])
               : std::span<const DescriptorCallInfo>();
  }
  /// The geometric preconditions of domain().actions[action] (atoms that name a descriptor and
  /// no predicate), in the order they are written.
  std::span<const DescriptorCallInfo> geometric_preconditions(std::size_t action) const {
    return action < gates_.size() ? std::span<const DescriptorCallInfo>(gates_[action])
                                  : std::span<const DescriptorCallInfo>();
  }

  /// Lower-case names of a table, in declaration order, for did-you-mean.
  std::vector<std::string_view> type_names() const;
  std::vector<std::string_view> constant_names() const;
  std::vector<std::string_view> predicate_names() const;
  std::vector<std::string_view> function_names() const;
  std::vector<std::string_view> attribute_names() const;

 private:
  class Builder;
  bool is_subtype_slow(TypeId sub, TypeId super) const;

  const syntax::Domain* domain_ = nullptr;
  std::vector<TypeInfo> types_;
  NameIndex type_index_;
  // Pre/post numbers of a depth-first walk over the first-parent tree: `sub` descends from
  // `super` along first parents iff pre[super] <= pre[sub] && post[sub] <= post[super]. Types
  // with a second parent somewhere up their chain fall back to a walk.
  std::vector<std::uint32_t> pre_, post_;
  std::vector<char> multi_parent_chain_;

  std::vector<ConstantInfo> constants_;
  NameIndex constant_index_;
  std::vector<SignatureInfo> predicates_;
  std::vector<TypeSet> predicate_param_types_;  // what predicates_[k].param_types view
  NameIndex predicate_index_;
  std::vector<SignatureInfo> functions_;
  std::vector<TypeSet> function_param_types_;
  NameIndex function_index_;
  std::vector<AttributeInfo> attributes_;
  NameIndex attribute_index_;  // name -> position in attribute_groups_
  std::vector<std::vector<const AttributeInfo*>> attribute_groups_;  // declarations by name
  NameIndex action_index_;  // name -> position in domain().actions
  std::vector<std::vector<DescriptorCallInfo>> motion_calls_;  // per action
  std::vector<std::vector<DescriptorCallInfo>> gates_;         // per action
};

}  // namespace mdesc::sema
