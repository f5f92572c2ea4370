#pragma once
// Counts heap allocations of the current thread, so tests can prove a code path allocates
// nothing (tests/support/alloc_counter.cpp replaces the global operator new).

#include <cstdint>

namespace mdesc::test {

/// Allocations (operator new calls) made by this thread so far.
std::uint64_t allocation_count();
/// Bytes currently allocated through operator new by all threads (peak tracking for
/// constant-memory tests).
std::int64_t live_bytes();
std::int64_t peak_live_bytes();
void reset_peak_live_bytes();

}  // namespace mdesc::test
