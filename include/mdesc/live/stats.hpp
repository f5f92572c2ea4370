#pragma once
// Constant-memory timing statistics for the loop: a histogram of 1 us bins (exact percentiles
// to the microsecond up to its range, the exact maximum beyond).

#include <cstdint>
#include <vector>

namespace mdesc::live {

/// Summary of durations, in seconds.
struct TimingStats {
  std::uint64_t count = 0;
  double p50 = 0, p99 = 0, max = 0, mean = 0;
};

class LatencyHistogram {
 public:
  /// Bins of `resolution` seconds up to `range` seconds; longer samples land in an overflow
  /// count and only the maximum keeps their value.
  explicit LatencyHistogram(double range = 0.1, double resolution = 1e-6);

  void add(double seconds);
  /// p50/p99 are bin upper edges (never below the true value); max and mean are exact.
  TimingStats summary() const;

 private:
  double quantile(double q) const;
  double resolution_;
  std::vector<std::uint32_t> bins_;
  std::uint64_t overflow_ = 0, count_ = 0;
  double max_ = 0, sum_ = 0;
};

}  // namespace mdesc::live
