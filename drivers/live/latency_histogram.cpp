#include "drivers/live/latency_histogram.h"

#include <algorithm>
#include <cmath>

namespace camstick::drivers {

void LatencyHistogram::add(double latency_s) {
  const double bin = std::floor(std::max(0.0, latency_s) / kBinS);
  ++bins_[static_cast<size_t>(std::min<double>(bin, kBins - 1))];
  ++count_;
  max_s_ = std::max(max_s_, latency_s);
}

double LatencyHistogram::quantile(double q) const {
  if (count_ == 0) return 0.0;
  // The smallest bin whose cumulative count reaches ceil(q * count).
  const long rank = std::max<long>(1, static_cast<long>(std::ceil(q * static_cast<double>(count_))));
  long cumulative = 0;
  for (int k = 0; k < kBins; ++k) {
    cumulative += bins_[static_cast<size_t>(k)];
    if (cumulative >= rank) return k == kBins - 1 ? max_s_ : std::min(max_s_, (k + 1) * kBinS);
  }
  return max_s_;
}

LatencySummary LatencyHistogram::summary() const {
  return {count_, 1e3 * quantile(0.5), 1e3 * quantile(0.99), 1e3 * max_s_};
}

}  // namespace camstick::drivers
