#pragma once
// Work items run on several threads, their results taken in input order: what eval, score
// and fit do with their traces, so that the output never depends on -j.
//
// Example:
// ```
// std::vector<std::string> out(paths.size());
// eval::run_ordered(
//     paths.size(), jobs, [&](std::size_t i) { out[i] = process(paths[i]); },
//     [&](std::size_t i) { std::cout << out[i]; return static_cast<bool>(std::cout); });
// ```

#include <cstddef>
#include <functional>

namespace mdesc::eval {

/// Calls `work(i)` for every i in [0, count), on `jobs` threads at once (on the calling thread
/// alone when jobs <= 1); `work` must be safe to call for different items at once. On the
/// calling thread, in input order: `emit(i)` as soon as item i and every item before it have
/// finished (results stream out while later items still run), and `progress(finished)`
/// whenever the number of finished items grows (several at once may count as one call; the
/// last call says `count`). Either may be empty. When `emit` returns false no further item is
/// started and run_ordered returns once the running ones have finished.
void run_ordered(std::size_t count, unsigned jobs, const std::function<void(std::size_t)>& work,
                 const std::function<bool(std::size_t)>& emit = {},
                 const std::function<void(std::size_t)>& progress = {});

}  // namespace mdesc::eval
