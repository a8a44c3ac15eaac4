#pragma once
/// The correlation in time of a tracker's error, from a series that holds nothing but
/// the error: the rigidity series' distance |t_H1_H2| (rigidity.h), whose deviation from
/// its mean is a projection of both controllers' errors, as the controllers are rigidly
/// joined. For the model eskf-gm takes (eskf_gm.h), a first-order Gauss-Markov error with
/// correlation time tau plus a white part of fraction f of the variance, the
/// autocorrelation is rho(lag) = (1 - f) exp(-lag / tau) for lag > 0; a sum or projection
/// of such errors of one tau is one too. The estimate fits log rho linearly over the lags
/// where rho >= kFitFloor (where the sample autocorrelation is well above its noise) and
/// gives `fusion: controller_noise: correlation_time_s` and `white_fraction` for a
/// recording. Its standard error, measured over seeds (tests/core/eval/
/// error_correlation_test.cpp), is about sqrt(10 tau / T) relative on tau and 0.015 on f
/// for T = 600 s, T the series' length: a recording of a few minutes gives tau to about
/// 10-20 %. Lags are in samples times the median interval: gaps in the series shift them.
#include <vector>

namespace camstick {

struct ErrorCorrelation {
  /// tau (s); 0 when the error is white: fewer than kMinLags lags with rho >= kFitFloor.
  double correlation_time_s = 0.0;
  double white_fraction = 1.0;     ///< f (dimensionless, [0, 1]); 1 when white
  double sample_interval_s = 0.0;  ///< the median interval of the series (s)
  double lag1_autocorrelation = 0.0;
  int lags_fitted = 0;
  long samples = 0;
};

constexpr double kFitFloor = 0.2;
constexpr int kMinLags = 3;

/// From `values` at the increasing stamps `t_s` (s); fewer than 100 samples give the
/// white answer with `samples` set (too short to say).
ErrorCorrelation error_correlation(const std::vector<double>& t_s, const std::vector<double>& values);

}  // namespace camstick
