#pragma once
// A flat hash index from lower-case names to table positions, for the declaration tables.
// Open addressing with linear probing in one array: a lookup touches one or two cache lines
// instead of a node-based map's bucket, node and key; a domain with tens of thousands of
// predicates is looked up once per atom.

#include <cstdint>
#include <optional>
#include <string_view>
#include <utility>
#include <vector>

namespace mdesc::sema {

class NameIndex {
 public:
  /// Inserts `key -> value` unless `key` is present. Returns the value stored for `key` and
  /// whether it was inserted. `key` must outlive the index (it views the AST).
  std::pair<std::uint32_t, bool> emplace(std::string_view key, std::uint32_t value);
  std::optional<std::uint32_t> find(std::string_view key) const;
  /// Room for `count` keys without growing (a table's size is known before it is filled).
  void reserve(std::size_t count);
  std::size_t size() const { return count_; }

 private:
  // A key of up to 8 bytes (most PDDL names) is kept in the slot itself: a lookup then reads
  // one cache line, not also the key's text wherever the AST holds it.
  struct Slot {
    std::uint64_t hash = 0;
    std::uint64_t key = 0;  ///< up to 8 bytes: the bytes themselves (see pack), else their address
    std::uint32_t size = 0;
    std::uint32_t value = kEmpty;
  };
  static constexpr std::uint32_t kEmpty = 0xffffffffu;
  static constexpr std::size_t kInlineKey = 8;
  static std::uint64_t hash_of(std::string_view key);
  static std::uint64_t pack(std::string_view key);  ///< what Slot::key holds for `key`
  static bool holds(const Slot& s, std::uint64_t hash, std::string_view key);
  void grow();
  void rehash(std::size_t size);  // size: a power of two

  std::vector<Slot> slots_;  // power-of-two size, at most half full
  std::size_t count_ = 0;
};

}  // namespace mdesc::sema
