#pragma once
// A grounding task: a domain and a world compiled into interned symbols and flat formula
// pools, ready for the grounder (grounder.hpp). Built once per (domain, world); immutable.
//
// Example:
// ```
// world::DomainSymbols symbols(model);   // model: sema::check_domain_model's
// auto task = ground::compile_task(symbols, world, diags);   // nullopt: see diags
// ground::Grounder g(*task);
// for (auto a : g.applicable()) std::cout << task->spell(a) << '\n';
// ```

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "mdesc/descriptor/geometry.hpp"
#include "mdesc/diag/diagnostic.hpp"
#include "mdesc/world/symbols.hpp"
#include "mdesc/world/world.hpp"

namespace mdesc::ground {

using ObjectId = std::uint32_t;
using PredId = std::uint32_t;
using SchemaId = std::uint32_t;
using AttributeId = std::uint32_t;
/// Index of a node in Task::nodes (conditions) or Task::effects.
using NodeRef = std::uint32_t;
inline constexpr NodeRef kNoNode = 0xFFFFFFFFu;

/// An argument: a variable slot of the enclosing schema/rule, or an object.
struct Term {
  std::uint32_t value = 0;
  bool is_var = false;
  friend bool operator==(const Term&, const Term&) = default;
};

enum class CondKind : std::uint8_t {
  kTrue,
  kFalse,
  kAtom,       ///< pred(terms)
  kEquals,     ///< terms[0] == terms[1]
  kGeometric,  ///< a gate descriptor on an attribute: (reachable ?c top)
  kNot,
  kAnd,
  kOr,
  kExists,
  kForall,  ///< quantified variable slots in `vars`, body = children[0]
};

/// One condition node; its terms, children and variables are ranges of the Task's pools.
struct CondNode {
  CondKind kind = CondKind::kTrue;
  PredId pred = 0;                                                             ///< kAtom
  AttributeId attribute = 0;                                                   ///< kGeometric
  descriptor::DescriptorId descriptor = descriptor::DescriptorId::kReachable;  ///< kGeometric
  std::uint32_t first_term = 0, term_count = 0;
  std::uint32_t first_child = 0, child_count = 0;
  std::uint32_t first_var = 0, var_count = 0;
  source::SourceRange range;
};

enum class EffKind : std::uint8_t {
  kNone,  ///< empty, or an ignored action-cost assignment
  kAdd,
  kDelete,  ///< pred(terms)
  kAnd,
  kWhen,    ///< condition `cond`, effect children[0]
  kForall,  ///< variable slots in `vars`, effect children[0]
};

struct EffNode {
  EffKind kind = EffKind::kNone;
  PredId pred = 0;
  NodeRef cond = kNoNode;  ///< kWhen
  std::uint32_t first_term = 0, term_count = 0;
  std::uint32_t first_child = 0, child_count = 0;
  std::uint32_t first_var = 0, var_count = 0;
  source::SourceRange range;
};

/// A variable slot: a parameter or a quantified variable. `domain` lists the objects of its
/// type (sorted by id); `member[o]` tests membership in O(1).
struct Variable {
  std::string name;  ///< "?o"
  world::TypeUnion types;
  std::uint32_t domain = 0;  ///< index into Task::domains
};

/// The objects of one type union, as a list and as a membership bitmap.
struct ObjectDomain {
  world::TypeUnion types;
  std::vector<ObjectId> objects;
  std::vector<bool> member;
};

/// One `:motion` call of a schema, resolved once when the task is compiled: what the
/// recognizer's motion table reads (it never goes back to the syntax tree).
struct MotionCall {
  descriptor::DescriptorId descriptor = descriptor::DescriptorId::kDirectionOf;
  /// The object whose attribute the call reads: a parameter slot of the schema
  /// (`is_var`), or an object of the task (a constant of the domain).
  Term object;
  AttributeId attribute = 0;
  double weight = 1.0;
  double number = 0.0;        ///< the trailing number, for a descriptor that takes one
  source::SourceRange range;  ///< the call in the domain file
};

struct Schema {
  std::string name;                ///< as written
  std::uint32_t param_count = 0;   ///< slots [0, param_count) are the parameters
  std::vector<Variable> vars;      ///< parameters, then quantified variables
  NodeRef precondition = kNoNode;  ///< kNoNode: always true
  NodeRef effect = kNoNode;
  bool has_geometry = false;  ///< the precondition has a geometric gate
  std::vector<PredId> reads;  ///< predicates the precondition mentions (sorted, unique)
  /// The :motion calls that can be costed, in order. A call with the wrong number of
  /// arguments, or an attribute the domain does not declare, is left out (lint reports it).
  std::vector<MotionCall> motion;
  source::SourceRange range;
};

/// `(:derived (head ?x..) body)`: slots [0, arity) are the head's variables.
struct DerivedRule {
  PredId head = 0;
  std::vector<Variable> vars;
  NodeRef body = kNoNode;
  std::uint32_t stratum = 0;
  bool has_geometry = false;  ///< the body has a geometric gate
  std::vector<PredId> reads;
  source::SourceRange range;
};

struct Predicate {
  std::string name;
  std::uint32_t arity = 0;
  bool fluent = false;  ///< changed by an effect, or derived
  bool derived = false;
};

/// Ground atom in a flat form.
struct GroundAtom {
  PredId pred = 0;
  std::vector<ObjectId> args;
};

struct Task {
  // ---- symbols
  std::vector<std::string> object_names;                   ///< as written; constants first
  std::vector<std::uint32_t> object_rank;                  ///< position in name order (for sorting)
  std::unordered_map<std::string, ObjectId> object_index;  ///< lower-cased name -> id
  std::vector<Predicate> predicates;
  std::unordered_map<std::string, PredId> predicate_index;
  std::vector<ObjectDomain> domains;
  std::vector<Schema> schemas;
  std::vector<SchemaId> schema_order;  ///< schemas sorted by name
  std::unordered_map<std::string, SchemaId> schema_index;
  std::vector<DerivedRule> derived;  ///< sorted by stratum
  std::uint32_t strata = 0;

  // ---- formula pools
  std::vector<CondNode> nodes;
  std::vector<EffNode> effects;
  std::vector<Term> terms;
  std::vector<std::uint32_t> children;     ///< node refs of And/Or/Not/quantifier bodies
  std::vector<std::uint32_t> var_slots;    ///< slots bound by quantifiers
  std::vector<std::uint32_t> var_domains;  ///< parallel to var_slots: each slot's domain

  // ---- world
  std::vector<GroundAtom> init;
  std::vector<std::string> attribute_names;  ///< lower-cased
  /// attributes[o * attribute_names.size() + a]; nullopt where the object lacks it.
  std::vector<std::optional<descriptor::AttributeValue>> attributes;
  std::optional<world::ReachabilitySphere> reachability;
  /// is_manipulator[o]: o is the world's manipulator, or an object of a type named
  /// `manipulator` (or below it). A grasp or release event ends an action whose effects bind
  /// such an object to another one, or free it (recognize::Engine::commit_event).
  std::vector<bool> is_manipulator;
  /// Notes on what grounding ignores (action costs), for the CLI to show with --verbose.
  std::vector<std::string> remarks;

  std::span<const Term> terms_of(const CondNode& n) const {
    return {terms.data() + n.first_term, n.term_count};
  }
  std::span<const Term> terms_of(const EffNode& n) const {
    return {terms.data() + n.first_term, n.term_count};
  }
  std::span<const std::uint32_t> children_of(const CondNode& n) const {
    return {children.data() + n.first_child, n.child_count};
  }
  std::span<const std::uint32_t> children_of(const EffNode& n) const {
    return {children.data() + n.first_child, n.child_count};
  }
  std::span<const std::uint32_t> vars_of(const CondNode& n) const {
    return {var_slots.data() + n.first_var, n.var_count};
  }
  std::span<const std::uint32_t> vars_of(const EffNode& n) const {
    return {var_slots.data() + n.first_var, n.var_count};
  }
  /// The objects the k-th quantified variable of a node ranges over.
  const ObjectDomain& quantified_domain(std::uint32_t first_var, std::uint32_t k) const {
    return domains[var_domains[first_var + k]];
  }
  const descriptor::AttributeValue* attribute(ObjectId o, AttributeId a) const {
    const auto& v = attributes[o * attribute_names.size() + a];
    return v ? &*v : nullptr;
  }
  std::optional<ObjectId> find_object(std::string_view name) const;
  std::optional<SchemaId> find_schema(std::string_view name) const;
  std::optional<AttributeId> find_attribute(std::string_view name) const;
  /// "(on sponge1 table1)".
  std::string spell(PredId pred, std::span<const ObjectId> args) const;
};

/// Compiles a domain and a (validated) world. Unsupported constructs (numeric fluents and
/// comparisons, durative actions) and references that do not resolve are reported to `diags`
/// with their location, and nullopt is returned. Action costs (`increase (total-cost) ...`)
/// are ignored and noted in Task::remarks.
std::optional<Task> compile_task(const world::DomainSymbols& symbols, const world::World& world,
                                 diag::DiagnosticEngine& diags);

}  // namespace mdesc::ground
