#include "core/fusion/chi_square.h"

#include <cmath>
#include <stdexcept>

namespace camstick::fusion {
namespace {

// Regularised lower incomplete gamma P(a, x): the power series converges fast for
// x < a + 1, the continued fraction of the upper part (modified Lentz) elsewhere.
double lower_gamma_series(double a, double x) {
  double term = 1.0 / a, sum = term;
  for (int n = 1; n < 100000; ++n) {
    term *= x / (a + n);
    sum += term;
    if (std::abs(term) < std::abs(sum) * 1e-16) break;
  }
  return sum * std::exp(-x + a * std::log(x) - std::lgamma(a));
}

double upper_gamma_fraction(double a, double x) {
  constexpr double kTiny = 1e-300;
  double b = x + 1.0 - a, c = 1.0 / kTiny, d = 1.0 / b, h = d;
  for (int i = 1; i < 100000; ++i) {
    const double an = -i * (i - a);
    b += 2.0;
    d = an * d + b;
    if (std::abs(d) < kTiny) d = kTiny;
    c = b + an / c;
    if (std::abs(c) < kTiny) c = kTiny;
    d = 1.0 / d;
    const double delta = d * c;
    h *= delta;
    if (std::abs(delta - 1.0) < 1e-16) break;
  }
  return std::exp(-x + a * std::log(x) - std::lgamma(a)) * h;
}

double regularized_lower_gamma(double a, double x) {
  if (x <= 0.0) return 0.0;
  return x < a + 1.0 ? lower_gamma_series(a, x) : 1.0 - upper_gamma_fraction(a, x);
}

}  // namespace

double chi_square_cdf(double x, double dof) {
  if (!(dof > 0.0)) throw std::invalid_argument("chi_square_cdf: dof must be > 0");
  return regularized_lower_gamma(0.5 * dof, 0.5 * x);
}

double chi_square_quantile(double probability, double dof) {
  if (!(probability > 0.0 && probability < 1.0)) {
    throw std::invalid_argument("chi_square_quantile: probability must be in (0, 1)");
  }
  if (!(dof > 0.0)) throw std::invalid_argument("chi_square_quantile: dof must be > 0");
  // Bracket, then bisect: the cdf is monotone, so this cannot fail; 200 halvings reach
  // the double resolution of any bracket.
  double lo = 0.0, hi = dof + 10.0 * std::sqrt(2.0 * dof) + 10.0;
  while (chi_square_cdf(hi, dof) < probability) hi *= 2.0;
  for (int i = 0; i < 200 && hi - lo > 1e-12 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    (chi_square_cdf(mid, dof) < probability ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

MeanBounds chi_square_mean_bounds(double dof, long n, double probability) {
  if (n < 1) throw std::invalid_argument("chi_square_mean_bounds: n must be >= 1");
  const double tail = 0.5 * (1.0 - probability);
  const double total = dof * static_cast<double>(n);
  return {chi_square_quantile(tail, total) / n, chi_square_quantile(1.0 - tail, total) / n};
}

}  // namespace camstick::fusion
