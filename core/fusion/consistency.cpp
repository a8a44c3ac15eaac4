#include "core/fusion/consistency.h"

#include <Eigen/Cholesky>
#include <stdexcept>

#include "core/geometry/se3.h"

namespace camstick::fusion {

double pose_nees(const CameraEstimate& estimate, const Pose& T_W_C_true) {
  const Vector6d xi = se3::log(estimate.T_W_C.inverse() * T_W_C_true);
  return xi.dot(Eigen::LLT<Matrix6d>(estimate.covariance).solve(xi));
}

NeesSummary summarize_nees(const std::vector<double>& t_s, const std::vector<double>& nees, double burn_in_s,
                           double spacing_s, double probability) {
  if (t_s.size() != nees.size()) throw std::invalid_argument("summarize_nees: t_s and nees differ in length");
  NeesSummary s;
  const double threshold = chi_square_quantile(probability, 6.0);
  double sum = 0.0, sum_all = 0.0;
  long all = 0, below = 0;
  double next = -1e300;
  for (size_t i = 0; i < t_s.size(); ++i) {
    if (t_s[i] < burn_in_s) continue;
    ++all;
    sum_all += nees[i];
    if (nees[i] <= threshold) ++below;
    if (t_s[i] >= next) {
      sum += nees[i];
      ++s.samples;
      next = t_s[i] + spacing_s;
    }
  }
  if (s.samples == 0) return s;
  s.mean = sum / s.samples;
  s.all_mean = sum_all / all;
  s.fraction_below = static_cast<double>(below) / all;
  s.bounds = chi_square_mean_bounds(6.0, s.samples, probability);
  s.within = s.mean >= s.bounds.lower && s.mean <= s.bounds.upper;
  return s;
}

}  // namespace camstick::fusion
