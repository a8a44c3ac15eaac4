#pragma once
/// One Statistics value computed one way for every table (after ov_eval): count, mean,
/// median, standard deviation (sample, n-1), min, max, RMSE, and the maximum absolute
/// deviation from the mean. Units are those of the input.
#include <vector>

namespace camstick {

struct Statistics {
  long count = 0;
  double mean = 0.0;
  double median = 0.0;
  double std = 0.0;  ///< sample standard deviation (n - 1); 0 for fewer than 2 values
  double min = 0.0;
  double max = 0.0;
  double rmse = 0.0;          ///< sqrt(mean(x^2))
  double max_deviation = 0.0; ///< max |x - mean|
};

/// Statistics of `values`; an empty input gives count 0 and zeros. NaNs are an error
/// (std::invalid_argument): every rejected value must have been counted before.
Statistics compute_statistics(const std::vector<double>& values);

/// Expected maximum of |X_i - mean| over n independent N(0, sigma^2) draws (numerical
/// integration of 1 - (2 Phi(x) - 1)^n), for the closed-form column of max deviations.
double expected_max_abs_gaussian(long n, double sigma);

}  // namespace camstick
