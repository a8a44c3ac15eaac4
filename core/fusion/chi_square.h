#pragma once
/// The chi-square distribution, for gating thresholds (the innovation's squared
/// Mahalanobis distance is chi-square with the measurement's dimension under a correct
/// model) and for NEES bounds (the mean of n independent chi-square(k) draws times n is
/// chi-square(n k)). Dimensionless.
namespace camstick::fusion {

/// P(X <= x) for X ~ chi-square(dof); dof > 0, x >= 0 (0 for x <= 0).
double chi_square_cdf(double x, double dof);

/// The x with chi_square_cdf(x, dof) = probability, for probability in (0, 1); accurate
/// to 1e-10 relative. Throws std::invalid_argument outside that range.
double chi_square_quantile(double probability, double dof);

/// Two-sided `probability` interval of the mean of n independent chi-square(dof) values
/// (e.g. probability 0.95 gives the 2.5 % and 97.5 % points of chi-square(n dof) / n).
struct MeanBounds {
  double lower = 0.0;
  double upper = 0.0;
};
MeanBounds chi_square_mean_bounds(double dof, long n, double probability);

}  // namespace camstick::fusion
