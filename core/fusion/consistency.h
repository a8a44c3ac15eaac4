#pragma once
/// Filter consistency against ground truth: the normalised estimation error squared
/// (NEES) of a camera pose, xi^T C^-1 xi with xi = log(T_est^-1 T_true) the body-frame
/// error [rho; phi] and C the estimate's covariance. A consistent filter's NEES is
/// chi-square(6): mean 6. Filter errors are correlated over the filter's time constant,
/// so the mean is tested on samples spaced further apart than that (spacing_s), which
/// are independent; its two-sided bounds are chi-square(6 n) / n.
#include <vector>

#include "core/fusion/chi_square.h"
#include "core/fusion/filter.h"

namespace camstick::fusion {

/// NEES of `estimate` against the true pose T_W_C_true (dimensionless).
double pose_nees(const CameraEstimate& estimate, const Pose& T_W_C_true);

struct NeesSummary {
  long samples = 0;       ///< decimated samples used for the mean
  double mean = 0.0;      ///< mean NEES of those samples
  MeanBounds bounds;      ///< `probability` bounds of that mean for a consistent filter
  bool within = false;    ///< bounds.lower <= mean <= bounds.upper
  double all_mean = 0.0;  ///< mean over every sample after the burn-in (not decimated)
  /// Fraction of all samples after the burn-in whose NEES is below the chi-square(6)
  /// quantile of `probability` (that fraction for a consistent filter).
  double fraction_below = 0.0;
};

/// Summary of NEES values at times t_s (s, increasing): samples before burn_in_s are
/// skipped (initial transient), then one every spacing_s is kept for the mean.
NeesSummary summarize_nees(const std::vector<double>& t_s, const std::vector<double>& nees, double burn_in_s,
                           double spacing_s, double probability = 0.95);

}  // namespace camstick::fusion
