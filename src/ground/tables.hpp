#pragma once
// Internal data structures of the grounder: interned tuples (atoms and grounded actions), a
// truth bitmap, and an index of the true atoms by predicate and argument position.
// Flat vectors throughout: no node-based containers on the hot paths.

#include <cstdint>
#include <optional>
#include <span>
#include <utility>
#include <vector>

#include "mdesc/ground/large_allocator.hpp"

namespace mdesc::ground {

using AtomId = std::uint32_t;

/// Interns tuples (tag, v1 .. vn) of 32-bit values; ids are dense, in insertion order.
/// The tag is a predicate id (atoms) or a schema id (grounded actions).
class TupleTable {
 public:
  TupleTable() { starts_.push_back(0); }

  /// Returns the tuple's id and whether it was new.
  std::pair<std::uint32_t, bool> insert(std::uint32_t tag, std::span<const std::uint32_t> values);
  std::optional<std::uint32_t> find(std::uint32_t tag, std::span<const std::uint32_t> values) const;

  std::uint32_t tag(std::uint32_t id) const { return data_[starts_[id]]; }
  std::span<const std::uint32_t> values(std::uint32_t id) const {
    return {data_.data() + starts_[id] + 1, starts_[id + 1] - starts_[id] - 1};
  }
  std::uint32_t size() const { return static_cast<std::uint32_t>(starts_.size() - 1); }
  void reserve(std::size_t tuples, std::size_t values);

 private:
  static std::uint64_t hash(std::uint32_t tag, std::span<const std::uint32_t> values);
  bool equal(std::uint32_t id, std::uint32_t tag, std::span<const std::uint32_t> values) const;
  void grow();
  static std::uint64_t slot_of(std::uint32_t hash, std::uint32_t id) {
    return (std::uint64_t{hash} << 32) | (std::uint64_t{id} + 1);
  }
  static std::uint32_t id_of(std::uint64_t slot) { return static_cast<std::uint32_t>(slot) - 1; }

  template <class T>
  using Array = std::vector<T, LargeAllocator<T>>;
  Array<std::uint32_t> data_;    // tag, values..., tag, values...
  Array<std::uint32_t> starts_;  // starts_[id] .. starts_[id + 1]
  Array<std::uint32_t> hashes_;  // per id, for rehashing without recomputing
  // Open addressing: (hash << 32) | (id + 1), 0 = empty. The hash sits beside the id so that
  // a probe compares it without a second, cache-missing load from hashes_ (on satellite's
  // million tuples that load was a fifth of the grounder's time).
  Array<std::uint64_t> slots_;
  std::uint32_t mask_ = 0;
};

/// A set of atom ids as a bitmap that grows on demand.
class AtomSet {
 public:
  bool test(AtomId a) const {
    const std::size_t w = a >> 6;
    return w < bits_.size() && ((bits_[w] >> (a & 63)) & 1u) != 0;
  }
  /// Sets bit `a`; returns true if it was clear.
  bool set(AtomId a) {
    const std::size_t w = a >> 6;
    if (w >= bits_.size()) bits_.resize(w + 1 + bits_.size() / 2, 0);
    const std::uint64_t bit = std::uint64_t{1} << (a & 63);
    const bool fresh = (bits_[w] & bit) == 0;
    bits_[w] |= bit;
    return fresh;
  }
  bool reset(AtomId a) {
    const std::size_t w = a >> 6;
    if (w >= bits_.size()) return false;
    const std::uint64_t bit = std::uint64_t{1} << (a & 63);
    const bool was = (bits_[w] & bit) != 0;
    bits_[w] &= ~bit;
    return was;
  }
  void clear() { bits_.clear(); }

 private:
  std::vector<std::uint64_t> bits_;
};

/// The atoms of a set, indexed by predicate and by (predicate, argument position, object),
/// so that a join finds the atoms matching a partly bound literal without a scan.
/// Supports removal (swap with the last element) for states that change.
class FactIndex {
 public:
  /// `arity[p]` for each predicate id; `indexed[p]` false skips the per-position lists of
  /// predicates that are never joined on (their atoms are still listed in all()).
  /// `removable` keeps the bookkeeping remove() needs (monotone uses skip it).
  void reset(std::span<const std::uint32_t> arity, std::span<const std::uint8_t> indexed,
             std::uint32_t object_count, bool removable);

  void add(AtomId a, std::uint32_t pred, std::span<const std::uint32_t> args);
  void remove(AtomId a, std::uint32_t pred, std::span<const std::uint32_t> args);

  std::span<const AtomId> all(std::uint32_t pred) const { return preds_[pred].all; }
  std::span<const AtomId> with(std::uint32_t pred, std::uint32_t pos, std::uint32_t object) const {
    const auto& p = preds_[pred];
    if (p.by_pos.empty()) return {};
    return p.by_pos[pos * objects_ + object];
  }
  bool indexed(std::uint32_t pred) const { return !preds_[pred].by_pos.empty(); }

 private:
  struct PredIndex {
    std::vector<AtomId> all;
    std::vector<std::vector<AtomId>> by_pos;  // [pos * objects + object]
    std::uint32_t arity = 0;
  };
  std::uint32_t& where(AtomId a, std::uint32_t k);
  static constexpr std::uint32_t kUnplaced = 0xFFFFFFFFu;

  std::vector<PredIndex> preds_;
  std::uint32_t objects_ = 0;
  bool removable_ = false;
  // Where atom a sits: where_[where_start_[a] + 0] in all, + 1 + pos in by_pos lists.
  std::vector<std::uint32_t> where_start_;
  std::vector<std::uint32_t> where_;
};

}  // namespace mdesc::ground
