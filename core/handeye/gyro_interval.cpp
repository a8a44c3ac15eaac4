#include "core/handeye/gyro_interval.h"

#include <algorithm>

#include "core/geometry/so3.h"

namespace camstick::handeye {

std::optional<GyroInterval> integrate_gyro(const std::vector<ImuSample>& samples, double t_a, double t_b,
                                           double max_sample_gap_s) {
  if (!(t_b > t_a) || samples.empty()) return std::nullopt;
  // The last sample at or before t_a holds from t_a.
  auto it = std::upper_bound(samples.begin(), samples.end(), t_a,
                             [](double t, const ImuSample& s) { return t < s.t_s; });
  if (it == samples.begin()) return std::nullopt;
  size_t j = static_cast<size_t>(std::distance(samples.begin(), it)) - 1;
  GyroInterval out;
  out.first_sample = j;
  out.duration_s = t_b - t_a;
  Eigen::Matrix3d delta = Eigen::Matrix3d::Identity();
  double t = t_a;
  while (t < t_b) {
    if (j + 1 >= samples.size()) return std::nullopt;  // nothing at or after t_b
    const double next = samples[j + 1].t_s;
    if (next - samples[j].t_s > max_sample_gap_s) return std::nullopt;
    const double end = std::min(next, t_b);
    const double dt = end - t;
    const Eigen::Vector3d theta = samples[j].gyro_rad_s * dt;
    const Eigen::Matrix3d step = so3::exp(theta);
    // delta(b) = prod exp((omega_j - b) dt_j): moving the bias term of step j to the right
    // end gives J <- step^T J - Jr(theta) dt.
    out.J_bias = step.transpose() * out.J_bias - so3::right_jacobian(theta) * dt;
    delta = delta * step;
    ++out.samples;
    t = end;
    ++j;
  }
  out.delta = Eigen::Quaterniond(so3::project_to_rotation(delta)).normalized();
  return out;
}

}  // namespace camstick::handeye
