#include "core/eval/error_correlation.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace camstick {

ErrorCorrelation error_correlation(const std::vector<double>& t_s, const std::vector<double>& values) {
  if (t_s.size() != values.size()) throw std::invalid_argument("error_correlation: t_s and values differ in length");
  ErrorCorrelation out;
  const size_t n = values.size();
  out.samples = static_cast<long>(n);
  if (n < 100) return out;
  std::vector<double> dt(n - 1);
  for (size_t i = 0; i + 1 < n; ++i) dt[i] = t_s[i + 1] - t_s[i];
  std::nth_element(dt.begin(), dt.begin() + static_cast<long>(dt.size() / 2), dt.end());
  out.sample_interval_s = dt[dt.size() / 2];
  double mean = 0.0;
  for (double v : values) mean += v;
  mean /= static_cast<double>(n);
  std::vector<double> x(n);
  double variance = 0.0;
  for (size_t i = 0; i < n; ++i) {
    x[i] = values[i] - mean;
    variance += x[i] * x[i];
  }
  if (!(variance > 0.0)) return out;
  const auto rho = [&](size_t k) {
    double s = 0.0;
    for (size_t i = 0; i + k < n; ++i) s += x[i] * x[i + k];
    return s / variance;
  };
  // Least squares of log rho(k) = log(1 - f) - k dt / tau over the lags above the floor,
  // up to a tenth of the series (longer lags have too few pairs).
  double sk = 0.0, sy = 0.0, skk = 0.0, sky = 0.0;
  int m = 0;
  out.lag1_autocorrelation = rho(1);
  for (size_t k = 1; k <= n / 10; ++k) {
    const double r = k == 1 ? out.lag1_autocorrelation : rho(k);
    if (!(r >= kFitFloor)) break;
    const double lag = static_cast<double>(k) * out.sample_interval_s, y = std::log(r);
    sk += lag;
    sy += y;
    skk += lag * lag;
    sky += lag * y;
    ++m;
  }
  out.lags_fitted = m;
  if (m < kMinLags) return out;
  const double slope = (m * sky - sk * sy) / (m * skk - sk * sk);
  const double intercept = (sy - slope * sk) / m;
  if (!(slope < 0.0)) return out;
  out.correlation_time_s = -1.0 / slope;
  out.white_fraction = std::clamp(1.0 - std::exp(intercept), 0.0, 1.0);
  return out;
}

}  // namespace camstick
