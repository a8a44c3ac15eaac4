#include "experiments/fusion_evaluation.h"

#include <cmath>
#include <stdexcept>

#include "core/fusion/fusion_yaml.h"
#include "core/geometry/pose_ops.h"

namespace camstick::experiments {

FusionErrors evaluate_run(const fusion::FusionRun& run, const Trajectory& truth) {
  if (run.estimates.size() != truth.size()) throw std::invalid_argument("evaluate_run: one truth per query");
  FusionErrors e;
  e.filter = run.filter;
  double sum_t = 0.0, sum_r = 0.0;
  for (size_t i = 0; i < truth.size(); ++i) {
    const fusion::CameraEstimate& est = run.estimates[i];
    if (!est.valid) {
      ++e.invalid;
      ++e.invalid_by_status[fusion::to_string(est.status)];
      continue;
    }
    const PoseError err = pose_error(truth[i].pose, est.T_W_C);
    e.t_s.push_back(est.t_s);
    e.translation_m.push_back(err.translation_m);
    e.rotation_rad.push_back(err.rotation_rad);
    e.nees.push_back(fusion::pose_nees(est, truth[i].pose));
    sum_t += err.translation_m;
    sum_r += err.rotation_rad;
  }
  if (!e.t_s.empty()) {
    e.translation_mean_m = sum_t / e.t_s.size();
    e.rotation_mean_rad = sum_r / e.t_s.size();
  }
  return e;
}

MergedQueries merge_queries(const std::vector<std::vector<double>>& sets_s) {
  MergedQueries merged;
  merged.set_count = sets_s.size();
  std::vector<size_t> next(sets_s.size(), 0);
  for (;;) {
    size_t pick = sets_s.size();
    for (size_t k = 0; k < sets_s.size(); ++k) {
      if (next[k] < sets_s[k].size() && (pick == sets_s.size() || sets_s[k][next[k]] < sets_s[pick][next[pick]]))
        pick = k;
    }
    if (pick == sets_s.size()) return merged;
    merged.times_s.push_back(sets_s[pick][next[pick]++]);
    merged.set.push_back(pick);
  }
}

std::vector<fusion::FusionRun> MergedQueries::split(const fusion::FusionRun& run) const {
  if (run.estimates.size() != times_s.size())
    throw std::invalid_argument("MergedQueries::split: one estimate per query");
  std::vector<fusion::FusionRun> parts(set_count, fusion::FusionRun{run.filter, {}, run.counters});
  for (size_t i = 0; i < times_s.size(); ++i) parts[set[i]].estimates.push_back(run.estimates[i]);
  return parts;
}

double expected_gaussian_norm(const Eigen::Matrix3d& covariance) {
  // x = L u with u standard normal; |x| = r |L s| with r ~ chi(3) independent of the
  // direction s, uniform on the sphere; E r = 2 sqrt(2 / pi).
  constexpr int kPoints = 4000;
  const double golden_angle = M_PI * (3.0 - std::sqrt(5.0));
  double sum = 0.0;
  for (int i = 0; i < kPoints; ++i) {
    const double z = 1.0 - (2.0 * i + 1.0) / kPoints;
    const double r = std::sqrt(1.0 - z * z);
    const Eigen::Vector3d s(r * std::cos(golden_angle * i), r * std::sin(golden_angle * i), z);
    sum += std::sqrt(s.dot(covariance * s));
  }
  return 2.0 * std::sqrt(2.0 / M_PI) * sum / kPoints;
}

}  // namespace camstick::experiments
