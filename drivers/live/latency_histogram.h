#pragma once
/// The latencies of a whole run in constant memory: 10 us bins from 0 to 1 s (a latency
/// beyond 1 s counts in the last bin; the exact maximum is kept), so that a node running
/// for hours still reports the p50 / p99 of everything it published. Plain C++; seconds.
#include <vector>

namespace camstick::drivers {

/// Percentiles of a set of latencies (ms) and how many there were.
struct LatencySummary {
  long count = 0;
  double p50_ms = 0, p99_ms = 0, max_ms = 0;
};

class LatencyHistogram {
 public:
  static constexpr double kBinS = 10e-6;  ///< bin width (s)
  static constexpr int kBins = 100000;    ///< 0 .. 1 s

  /// One latency (s); negative values (clocks apart) count in the first bin.
  void add(double latency_s);
  long count() const { return count_; }
  /// The upper edge of the bin holding the q-quantile (s), 0 < q <= 1 (the maximum when it
  /// is in the last bin, or when the edge is beyond it); 0 when empty.
  double quantile(double q) const;
  double max_s() const { return max_s_; }
  /// count, p50, p99 and max in ms, as node.yaml states them.
  LatencySummary summary() const;

 private:
  std::vector<long> bins_ = std::vector<long>(kBins, 0);
  long count_ = 0;
  double max_s_ = 0.0;
};

}  // namespace camstick::drivers
