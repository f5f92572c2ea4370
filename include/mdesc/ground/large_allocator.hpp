#pragma once
// An allocator for the grounder's few large arrays (interned tuples, their hash table, the
// grounded actions and their sort keys): blocks of 1 MiB and more are mapped on their own,
// aligned to 2 MiB and marked for transparent huge pages, so that filling them costs one page
// fault per 2 MiB instead of one per 4 KiB. On satellite p36 (430,000 actions, 50 MB of
// tables) the 4 KiB faults were a fifth of the process's time. Smaller blocks use
// std::allocator; where the system has no huge pages the block is still mapped, only not
// advised.
//
// Example:
// ```
// std::vector<std::uint32_t, ground::LargeAllocator<std::uint32_t>> ids;
// ```

#include <cstddef>
#include <cstdint>
#include <memory>
#include <new>

namespace mdesc::ground {

/// Maps `bytes` (rounded up to 2 MiB) aligned to 2 MiB, advised for huge pages; null when the
/// system has no memory for it.
void* map_large_block(std::size_t bytes) noexcept;
/// Unmaps a block of map_large_block(bytes).
void unmap_large_block(void* p, std::size_t bytes) noexcept;

template <class T>
struct LargeAllocator {
  using value_type = T;
  /// From this size on a block is mapped on its own.
  static constexpr std::size_t kLargeBytes = std::size_t{1} << 20;

  LargeAllocator() = default;
  template <class U>
  LargeAllocator(const LargeAllocator<U>&) noexcept {}  // NOLINT: rebinding is implicit

  T* allocate(std::size_t n) {
    const std::size_t bytes = n * sizeof(T);
    if (bytes < kLargeBytes) return std::allocator<T>().allocate(n);
    // Large blocks always come from the mapping (so deallocate can tell by the size alone).
    if (void* p = map_large_block(bytes)) return static_cast<T*>(p);
    throw std::bad_alloc();
  }
  void deallocate(T* p, std::size_t n) noexcept {
    const std::size_t bytes = n * sizeof(T);
    if (bytes < kLargeBytes)
      std::allocator<T>().deallocate(p, n);
    else
      unmap_large_block(p, bytes);
  }
  template <class U>
  bool operator==(const LargeAllocator<U>&) const noexcept {
    return true;
  }
};

}  // namespace mdesc::ground
