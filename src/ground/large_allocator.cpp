#include "mdesc/ground/large_allocator.hpp"

#include <sys/mman.h>

#include <cstdint>

namespace mdesc::ground {
namespace {

constexpr std::size_t kHugePage = std::size_t{2} << 20;

std::size_t rounded(std::size_t bytes) { return (bytes + kHugePage - 1) & ~(kHugePage - 1); }

}  // namespace

void* map_large_block(std::size_t bytes) noexcept {
  const std::size_t size = rounded(bytes);
  // One huge page more than asked, then the ends cut off, for a 2 MiB aligned block: only an
  // aligned 2 MiB range can be backed by a huge page.
  const std::size_t span = size + kHugePage;
  void* raw = ::mmap(nullptr, span, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (raw == MAP_FAILED) return nullptr;
  const auto base = reinterpret_cast<std::uintptr_t>(raw);
  const std::uintptr_t aligned = (base + kHugePage - 1) & ~(std::uintptr_t{kHugePage} - 1);
  if (aligned > base) ::munmap(raw, aligned - base);
  const std::uintptr_t end = base + span;
  if (end > aligned + size) ::munmap(reinterpret_cast<void*>(aligned + size), end - aligned - size);
  void* block = reinterpret_cast<void*>(aligned);
#ifdef MADV_HUGEPAGE
  ::madvise(block, size, MADV_HUGEPAGE);  // advice only: without huge pages it still works
#endif
  return block;
}

void unmap_large_block(void* p, std::size_t bytes) noexcept { ::munmap(p, rounded(bytes)); }

}  // namespace mdesc::ground
