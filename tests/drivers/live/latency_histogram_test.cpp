// The whole-run latency histogram against the exact order statistics of the same draws:
// its quantiles are the upper edge of the bin of the exact one (at most one 10 us bin
// above it, never below), its maximum exact.
#include "drivers/live/latency_histogram.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace camstick::drivers {
namespace {

TEST(LatencyHistogram, QuantilesWithinOneBinOfTheExactOrderStatistics) {
  std::mt19937_64 random(7);
  std::exponential_distribution<double> latency(1.0 / 0.4e-3);  // mean 0.4 ms
  LatencyHistogram h;
  std::vector<double> all;
  for (int i = 0; i < 20000; ++i) {
    const double x = latency(random);
    h.add(x);
    all.push_back(x);
  }
  h.add(2.5);  // beyond the last bin
  all.push_back(2.5);
  std::sort(all.begin(), all.end());
  EXPECT_EQ(h.count(), static_cast<long>(all.size()));
  EXPECT_EQ(h.max_s(), 2.5);
  for (double q : {0.5, 0.9, 0.99, 0.999}) {
    const double exact = all[static_cast<size_t>(std::ceil(q * all.size())) - 1];
    EXPECT_GE(h.quantile(q), exact) << q;
    EXPECT_LE(h.quantile(q), exact + LatencyHistogram::kBinS) << q;
  }
  EXPECT_EQ(h.quantile(1.0), 2.5);
  EXPECT_EQ(LatencyHistogram().quantile(0.5), 0.0);
}

}  // namespace
}  // namespace camstick::drivers
