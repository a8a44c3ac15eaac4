#include "core/eval/statistics.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace camstick {

Statistics compute_statistics(const std::vector<double>& values) {
  Statistics s;
  s.count = static_cast<long>(values.size());
  if (values.empty()) return s;
  for (double v : values) {
    if (!std::isfinite(v)) throw std::invalid_argument("compute_statistics: non-finite value");
  }
  // Kahan-free two-pass sums are exact enough for 1e6 values of similar magnitude.
  const double n = static_cast<double>(values.size());
  s.mean = std::accumulate(values.begin(), values.end(), 0.0) / n;
  double squares = 0.0, deviations = 0.0;
  s.min = values.front();
  s.max = values.front();
  for (double v : values) {
    squares += v * v;
    deviations += (v - s.mean) * (v - s.mean);
    s.min = std::min(s.min, v);
    s.max = std::max(s.max, v);
    s.max_deviation = std::max(s.max_deviation, std::abs(v - s.mean));
  }
  s.rmse = std::sqrt(squares / n);
  s.std = values.size() > 1 ? std::sqrt(deviations / (n - 1.0)) : 0.0;
  std::vector<double> sorted = values;
  std::sort(sorted.begin(), sorted.end());
  const size_t mid = sorted.size() / 2;
  s.median = sorted.size() % 2 ? sorted[mid] : 0.5 * (sorted[mid - 1] + sorted[mid]);
  return s;
}

double expected_max_abs_gaussian(long n, double sigma) {
  if (n <= 0) return 0.0;
  // E[M] = integral_0^inf P(M > x) dx with P(M <= x) = erf(x / sqrt 2)^n.
  const double upper = 12.0;
  const int steps = 24000;
  const double h = upper / steps;
  double sum = 0.0;
  for (int i = 0; i <= steps; ++i) {
    const double x = i * h;
    const double tail = 1.0 - std::pow(std::erf(x / std::sqrt(2.0)), static_cast<double>(n));
    sum += (i == 0 || i == steps ? 0.5 : 1.0) * tail;
  }
  return sigma * sum * h;
}

}  // namespace camstick
