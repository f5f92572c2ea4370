#include "tables.hpp"

#include <algorithm>
#include <cstring>

namespace mdesc::ground {

std::uint64_t TupleTable::hash(std::uint32_t tag, std::span<const std::uint32_t> values) {
  // 64-bit multiply-xorshift mixing per value, then a murmur3 finaliser.
  std::uint64_t h = 0x9E3779B97F4A7C15ull ^ (std::uint64_t{tag} << 32) ^ values.size();
  for (std::uint32_t v : values) {
    h ^= v;
    h *= 0xFF51AFD7ED558CCDull;
    h ^= h >> 29;
  }
  h ^= h >> 33;
  h *= 0xC4CEB9FE1A85EC53ull;
  h ^= h >> 33;
  return h;
}

bool TupleTable::equal(std::uint32_t id, std::uint32_t tag,
                       std::span<const std::uint32_t> values) const {
  const std::uint32_t s = starts_[id];
  if (data_[s] != tag || starts_[id + 1] - s - 1 != values.size()) return false;
  return values.empty() || std::memcmp(data_.data() + s + 1, values.data(),
                                       values.size() * sizeof(std::uint32_t)) == 0;
}

void TupleTable::reserve(std::size_t tuples, std::size_t values) {
  data_.reserve(tuples + values);
  starts_.reserve(tuples + 1);
  hashes_.reserve(tuples);
}

void TupleTable::grow() {
  const std::size_t capacity = slots_.empty() ? 64 : slots_.size() * 2;
  slots_.assign(capacity, 0);
  mask_ = static_cast<std::uint32_t>(capacity - 1);
  for (std::uint32_t id = 0; id < hashes_.size(); ++id) {
    std::uint32_t i = hashes_[id] & mask_;
    while (slots_[i] != 0) i = (i + 1) & mask_;
    slots_[i] = slot_of(hashes_[id], id);
  }
}

std::optional<std::uint32_t> TupleTable::find(std::uint32_t tag,
                                              std::span<const std::uint32_t> values) const {
  if (slots_.empty()) return std::nullopt;
  const auto h = static_cast<std::uint32_t>(hash(tag, values));
  for (std::uint32_t i = h & mask_; slots_[i] != 0; i = (i + 1) & mask_) {
    const std::uint64_t slot = slots_[i];
    if (static_cast<std::uint32_t>(slot >> 32) == h && equal(id_of(slot), tag, values))
      return id_of(slot);
  }
  return std::nullopt;
}

std::pair<std::uint32_t, bool> TupleTable::insert(std::uint32_t tag,
                                                  std::span<const std::uint32_t> values) {
  if ((hashes_.size() + 1) * 2 > slots_.size()) grow();  // load factor <= 1/2
  const auto h = static_cast<std::uint32_t>(hash(tag, values));
  std::uint32_t i = h & mask_;
  for (; slots_[i] != 0; i = (i + 1) & mask_) {
    const std::uint64_t slot = slots_[i];
    if (static_cast<std::uint32_t>(slot >> 32) == h && equal(id_of(slot), tag, values))
      return {id_of(slot), false};
  }
  const auto id = static_cast<std::uint32_t>(hashes_.size());
  slots_[i] = slot_of(h, id);
  hashes_.push_back(h);
  // Element by element: a range insert calls memmove, dearer than copying a few values.
  data_.push_back(tag);
  for (const std::uint32_t v : values) data_.push_back(v);
  starts_.push_back(static_cast<std::uint32_t>(data_.size()));
  return {id, true};
}

void FactIndex::reset(std::span<const std::uint32_t> arity, std::span<const std::uint8_t> indexed,
                      std::uint32_t object_count, bool removable) {
  objects_ = object_count;
  removable_ = removable;
  preds_.assign(arity.size(), {});
  for (std::size_t p = 0; p < arity.size(); ++p) {
    preds_[p].arity = arity[p];
    if (indexed[p]) preds_[p].by_pos.resize(std::size_t{arity[p]} * object_count);
  }
  where_start_.clear();
  where_.clear();
}

std::uint32_t& FactIndex::where(AtomId a, std::uint32_t k) { return where_[where_start_[a] + k]; }

void FactIndex::add(AtomId a, std::uint32_t pred, std::span<const std::uint32_t> args) {
  PredIndex& p = preds_[pred];
  if (removable_) {
    if (a >= where_start_.size()) where_start_.resize(a + 1 + where_start_.size() / 2, kUnplaced);
    if (where_start_[a] == kUnplaced) {
      where_start_[a] = static_cast<std::uint32_t>(where_.size());
      where_.resize(where_.size() + 1 + (p.by_pos.empty() ? 0 : args.size()));
    }
    where(a, 0) = static_cast<std::uint32_t>(p.all.size());
  }
  p.all.push_back(a);
  if (p.by_pos.empty()) return;
  for (std::uint32_t k = 0; k < args.size(); ++k) {
    auto& list = p.by_pos[k * objects_ + args[k]];
    if (removable_) where(a, 1 + k) = static_cast<std::uint32_t>(list.size());
    list.push_back(a);
  }
}

void FactIndex::remove(AtomId a, std::uint32_t pred, std::span<const std::uint32_t> args) {
  PredIndex& p = preds_[pred];
  auto unlink = [&](std::vector<AtomId>& list, std::uint32_t k) {
    const std::uint32_t at = where(a, k);
    const AtomId last = list.back();
    list[at] = last;
    where(last, k) = at;
    list.pop_back();
  };
  unlink(p.all, 0);
  if (p.by_pos.empty()) return;
  for (std::uint32_t k = 0; k < args.size(); ++k) unlink(p.by_pos[k * objects_ + args[k]], 1 + k);
}

}  // namespace mdesc::ground
