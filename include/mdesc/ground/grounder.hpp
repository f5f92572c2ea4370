#pragma once
// The grounder: which grounded actions are applicable in the current state, what committing
// one changes, and which actions can ever become applicable (relaxed reachability).
//
// The recognizer's loop:
// ```
// ground::Grounder g(task);                       // prepares indexes; state = the world's init
// const auto& now = g.applicable();               // sorted; cached per schema
// auto change = g.apply(now[0]);                  // commit: effects change the state
// const auto& next = g.applicable();              // recomputes only schemas that read a
//                                                 // predicate the commit changed
// g.set_attribute(cup, top, moved);               // perception: geometric gates re-evaluated
// ```

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "mdesc/diag/expected.hpp"
#include "mdesc/ground/large_allocator.hpp"
#include "mdesc/ground/task.hpp"

namespace mdesc::ground {

/// A grounded action viewed in place: a schema and one object per parameter.
struct ActionRef {
  SchemaId schema = 0;
  std::span<const ObjectId> args;
};

/// A grounded action that owns its arguments.
struct GroundAction {
  SchemaId schema = 0;
  std::vector<ObjectId> args;
  operator ActionRef() const { return {schema, args}; }
  friend bool operator==(const GroundAction&, const GroundAction&) = default;
};

/// Grounded actions in one flat buffer (no allocation per action).
class GroundActionList {
 public:
  std::size_t size() const { return schemas_.size(); }
  bool empty() const { return schemas_.empty(); }
  ActionRef operator[](std::size_t i) const {
    return {schemas_[i], {args_.data() + starts_[i], starts_[i + 1] - starts_[i]}};
  }
  void push(SchemaId schema, std::span<const ObjectId> args);
  void append(const GroundActionList& other);
  void clear();
  /// Sorts by action name, then by the arguments' names (the order `mdesc ground` prints).
  void sort(const Task& task);
  GroundAction value(std::size_t i) const;

  class Iterator {
   public:
    Iterator(const GroundActionList* list, std::size_t i) : list_(list), i_(i) {}
    ActionRef operator*() const { return (*list_)[i_]; }
    Iterator& operator++() {
      ++i_;
      return *this;
    }
    bool operator!=(const Iterator& o) const { return i_ != o.i_; }

   private:
    const GroundActionList* list_;
    std::size_t i_;
  };
  Iterator begin() const { return {this, 0}; }
  Iterator end() const { return {this, size()}; }

 private:
  // Large lists (satellite p36 has 430,000 actions) fill huge pages (large_allocator.hpp).
  std::vector<SchemaId, LargeAllocator<SchemaId>> schemas_;
  std::vector<std::uint32_t, LargeAllocator<std::uint32_t>> starts_{0};
  std::vector<ObjectId, LargeAllocator<ObjectId>> args_;
};

/// "(pick sponge1 table1 jaco)".
std::string spell(const Task& task, ActionRef action);

/// Reads "pick sponge1 table1 jaco" or "(pick sponge1 table1 jaco)" (case-insensitive), or
/// fails with MD0900 BadOptionValue saying why, with a did-you-mean for an unknown action or
/// object name (callers that read the text from a trace report it as theirs, e.g. MD0703).
diag::Expected<GroundAction> parse_action(const Task& task, std::string_view text);

/// What a commit changed (atoms whose truth flipped), in the order applied.
struct StateChange {
  std::vector<GroundAtom> added;
  std::vector<GroundAtom> deleted;
  bool empty() const { return added.empty() && deleted.empty(); }
};

/// Work counters, for tests and benchmarks of the incremental behaviour.
struct GrounderStats {
  std::uint64_t queries = 0;             ///< applicable() calls
  std::uint64_t schemas_recomputed = 0;  ///< per-schema joins run by applicable()
  std::uint64_t derived_recomputed = 0;  ///< derived-predicate fixpoints run
};

class Grounder {
 public:
  /// Prepares the indexes and sets the state to the task's init (plus derived atoms).
  /// `task` must outlive the grounder.
  explicit Grounder(const Task& task);
  ~Grounder();
  Grounder(Grounder&&) noexcept;
  Grounder& operator=(Grounder&&) noexcept;

  const Task& task() const;

  /// The grounded actions applicable in the current state, sorted (action name, arguments).
  /// Per-schema results are cached; after apply() or set_attribute() only the schemas whose
  /// precondition reads a changed predicate (or a geometric gate) are joined again. The
  /// reference stays valid until the next non-const call.
  const GroundActionList& applicable();
  /// The same set computed from scratch, bypassing and not touching the cache.
  GroundActionList applicable_from_scratch() const;
  /// Whether `action` is applicable now (arguments of the right types, precondition true).
  bool is_applicable(ActionRef action) const;

  /// Commits `action`: evaluates its effects in the current state (conditional effects and
  /// `forall` included; deletes first, then adds, so an atom both added and deleted stays
  /// true), updates the derived atoms, and marks the affected schemas. The precondition is
  /// not checked: call is_applicable() where that matters.
  StateChange apply(ActionRef action);

  /// Replaces an attribute value (the object moved); geometric gates are re-evaluated on the
  /// next applicable().
  void set_attribute(ObjectId object, AttributeId attribute,
                     const descriptor::AttributeValue& value);

  /// Relaxed reachability from the current state: the grounded actions that the delete-relaxed
  /// task can ever apply, by a semi-naive Datalog fixpoint, and that have an effect (the set
  /// Fast Downward's translator instantiates). Sorted like applicable().
  GroundActionList reachable() const;

  /// Whether a ground atom (a fact or a derived atom) is true now.
  bool holds(PredId pred, std::span<const ObjectId> args) const;
  /// The true atoms now (facts and derived), sorted by predicate then argument ids.
  std::vector<GroundAtom> facts() const;
  /// Replaces the state by `facts` (derived atoms are recomputed); clears the caches.
  void reset(std::span<const GroundAtom> facts);

  const GrounderStats& stats() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Relaxed reachability from the task's init, without keeping a grounder.
GroundActionList reachable_actions(const Task& task);

/// The schemas that no grounding can ever make applicable from the task's init: not one of
/// their groundings has a precondition that holds in the delete relaxation (effects or not).
/// Sorted by id. Throws GroundingLimitExceeded past `budget` steps of work (0: unlimited).
std::vector<SchemaId> never_applicable_schemas(const Task& task, std::uint64_t budget);

}  // namespace mdesc::ground
