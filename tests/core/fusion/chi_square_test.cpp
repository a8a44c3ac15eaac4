#include "core/fusion/chi_square.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace camstick::fusion {
namespace {

// Reference quantiles from the standard tables (Abramowitz and Stegun 26.4), given there
// to 4-6 significant digits; the tolerance is half a unit of the last printed digit.
TEST(ChiSquare, QuantilesMatchTables) {
  EXPECT_NEAR(chi_square_quantile(0.95, 6.0), 12.5916, 5e-5);
  EXPECT_NEAR(chi_square_quantile(0.999, 6.0), 22.4577, 5e-5);
  EXPECT_NEAR(chi_square_quantile(0.99, 1.0), 6.63490, 5e-6);
  EXPECT_NEAR(chi_square_quantile(0.05, 2.0), 0.102587, 5e-7);
  EXPECT_NEAR(chi_square_quantile(0.025, 100.0), 74.2219, 5e-5);
  EXPECT_NEAR(chi_square_quantile(0.975, 100.0), 129.561, 5e-4);
}

TEST(ChiSquare, CdfInvertsQuantileAndHasClosedFormForTwoDof) {
  for (double dof : {1.0, 2.0, 6.0, 12.0, 600.0}) {
    for (double p : {1e-6, 0.025, 0.5, 0.975, 0.9999}) {
      EXPECT_NEAR(chi_square_cdf(chi_square_quantile(p, dof), dof), p, 1e-10) << "dof " << dof << " p " << p;
    }
  }
  // chi-square(2) is exponential with mean 2: F(x) = 1 - exp(-x / 2).
  for (double x : {0.01, 1.0, 5.0, 30.0}) EXPECT_NEAR(chi_square_cdf(x, 2.0), 1.0 - std::exp(-0.5 * x), 1e-13);
}

TEST(ChiSquare, MeanBoundsAreTheScaledQuantiles) {
  const MeanBounds b = chi_square_mean_bounds(6.0, 100, 0.95);
  EXPECT_NEAR(b.lower, chi_square_quantile(0.025, 600.0) / 100.0, 1e-12);
  EXPECT_NEAR(b.upper, chi_square_quantile(0.975, 600.0) / 100.0, 1e-12);
  // For large n the mean is about normal with std sqrt(2 dof / n): 6 +- 1.96 sqrt(0.12);
  // the skewness of chi-square(600) moves both points up by about 0.02 (Wilson-Hilferty).
  EXPECT_NEAR(b.lower, 6.0 - 1.96 * std::sqrt(0.12), 0.03);
  EXPECT_NEAR(b.upper, 6.0 + 1.96 * std::sqrt(0.12), 0.03);
}

TEST(ChiSquare, RejectsProbabilitiesOutsideTheOpenInterval) {
  EXPECT_THROW(chi_square_quantile(1.0, 6.0), std::invalid_argument);
  EXPECT_THROW(chi_square_quantile(0.0, 6.0), std::invalid_argument);
  EXPECT_THROW(chi_square_cdf(1.0, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace camstick::fusion
