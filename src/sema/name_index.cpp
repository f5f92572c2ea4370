#include "mdesc/sema/name_index.hpp"

#include <cstdint>
#include <cstring>

namespace mdesc::sema {

std::uint64_t NameIndex::hash_of(std::string_view key) {
  // FNV-1a: names are short, and this needs no tables or alignment.
  std::uint64_t h = 14695981039346656037ull;
  for (char c : key) {
    h ^= static_cast<unsigned char>(c);
    h *= 1099511628211ull;
  }
  return h;
}

std::uint64_t NameIndex::pack(std::string_view key) {
  if (key.size() > kInlineKey) return reinterpret_cast<std::uintptr_t>(key.data());
  std::uint64_t bytes = 0;
  for (std::size_t i = 0; i < key.size(); ++i)
    bytes |= std::uint64_t{static_cast<unsigned char>(key[i])} << (8 * i);
  return bytes;
}

bool NameIndex::holds(const Slot& s, std::uint64_t hash, std::string_view key) {
  if (s.hash != hash || s.size != key.size()) return false;
  if (key.size() <= kInlineKey) return s.key == pack(key);
  return std::memcmp(reinterpret_cast<const char*>(s.key), key.data(), key.size()) == 0;
}

void NameIndex::reserve(std::size_t count) {
  std::size_t size = slots_.empty() ? 16 : slots_.size();
  while (count * 2 > size) size *= 2;
  if (size > slots_.size()) rehash(size);
}

void NameIndex::grow() { rehash(slots_.empty() ? 16 : slots_.size() * 2); }

void NameIndex::rehash(std::size_t size) {
  std::vector<Slot> old = std::move(slots_);
  slots_.assign(size, Slot{});
  const std::size_t mask = slots_.size() - 1;
  for (const Slot& s : old) {
    if (s.value == kEmpty) continue;
    std::size_t i = s.hash & mask;
    while (slots_[i].value != kEmpty) i = (i + 1) & mask;
    slots_[i] = s;
  }
}

std::pair<std::uint32_t, bool> NameIndex::emplace(std::string_view key, std::uint32_t value) {
  if ((count_ + 1) * 2 > slots_.size()) grow();
  const std::uint64_t h = hash_of(key);
  const std::size_t mask = slots_.size() - 1;
  for (std::size_t i = h & mask;; i = (i + 1) & mask) {
    Slot& s = slots_[i];
    if (s.value == kEmpty) {
      s = Slot{h, pack(key), static_cast<std::uint32_t>(key.size()), value};
      ++count_;
      return {value, true};
    }
    if (holds(s, h, key)) return {s.value, false};
  }
}

std::optional<std::uint32_t> NameIndex::find(std::string_view key) const {
  if (slots_.empty()) return std::nullopt;
  const std::uint64_t h = hash_of(key);
  const std::size_t mask = slots_.size() - 1;
  for (std::size_t i = h & mask;; i = (i + 1) & mask) {
    const Slot& s = slots_[i];
    if (s.value == kEmpty) return std::nullopt;
    if (holds(s, h, key)) return s.value;
  }
}

}  // namespace mdesc::sema
