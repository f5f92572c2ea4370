#include "mdesc/live/stats.hpp"

#include <algorithm>
#include <cmath>

namespace mdesc::live {

LatencyHistogram::LatencyHistogram(double range, double resolution)
    : resolution_(resolution), bins_(static_cast<std::size_t>(std::ceil(range / resolution)), 0) {}

void LatencyHistogram::add(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) seconds = 0;
  ++count_;
  sum_ += seconds;
  max_ = std::max(max_, seconds);
  // Bin i holds (i * res, (i + 1) * res]; the upper edge is reported, so a percentile is
  // never below the true value.
  const double idx = std::ceil(seconds / resolution_) - 1.0;
  const auto bin = idx < 0 ? std::size_t{0} : static_cast<std::size_t>(idx);
  if (bin >= bins_.size()) {
    ++overflow_;
  } else {
    ++bins_[bin];
  }
}

double LatencyHistogram::quantile(double q) const {
  if (count_ == 0) return 0;
  // Rank of the q-quantile, 1-based (nearest-rank definition).
  const auto rank = static_cast<std::uint64_t>(std::ceil(q * static_cast<double>(count_)));
  std::uint64_t seen = 0;
  for (std::size_t i = 0; i < bins_.size(); ++i) {
    seen += bins_[i];
    if (seen >= std::max<std::uint64_t>(rank, 1)) {
      return std::min(static_cast<double>(i + 1) * resolution_, max_);
    }
  }
  return max_;  // in the overflow: only the maximum is known
}

TimingStats LatencyHistogram::summary() const {
  TimingStats s;
  s.count = count_;
  if (count_ == 0) return s;
  s.p50 = quantile(0.50);
  s.p99 = quantile(0.99);
  s.max = max_;
  s.mean = sum_ / static_cast<double>(count_);
  return s;
}

}  // namespace mdesc::live
