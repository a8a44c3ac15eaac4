#include "core/units.h"
#include "core/handeye/degeneracy.h"

#include <fmt/format.h>

#include <Eigen/Eigenvalues>
#include <cmath>

#include "core/errors.h"
#include "core/geometry/so3.h"

namespace camstick::handeye {
namespace {
constexpr double kRadToDeg = units::kDegPerRad;
}

MotionSummary summarize_motion(const PairSet& pairs, long sample_count) {
  MotionSummary s;
  s.samples = sample_count;
  s.pairs = static_cast<long>(pairs.pairs.size());
  s.max_rotation_rad = pairs.max_rotation_rad;
  // Scatter of the rotation vectors: weighting each axis by its angle squared lets the
  // large, well-determined rotations dominate and keeps noisy small ones from faking a
  // second axis.
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (const MotionPair& pair : pairs.pairs) {
    const Eigen::Vector3d a = so3::log(pair.A.linear());
    scatter += a * a.transpose();
  }
  if (s.pairs == 0) return s;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(scatter);
  const double l1 = std::max(eigen.eigenvalues()(2), 0.0);
  const double l2 = std::max(eigen.eigenvalues()(1), 0.0);
  s.main_axis_H = eigen.eigenvectors().col(2);
  s.axis_spread_rad = l1 > 0.0 ? std::atan(std::sqrt(l2 / l1)) : 0.0;
  return s;
}

MotionSummary check_motion(const PairSet& pairs, long sample_count, const MotionCheckOptions& options) {
  const MotionSummary s = summarize_motion(pairs, sample_count);
  const std::string hint = "rotate the camera about at least two non-parallel axes while it keeps the target in view";
  if (sample_count < options.min_samples) {
    throw DegenerateInputError(fmt::format(
        "too few samples for a hand-eye calibration: {} (expected at least {}); record more images, {}",
        sample_count, options.min_samples, hint));
  }
  if (s.pairs == 0) {
    throw DegenerateInputError(fmt::format(
        "the motion is a pure translation: no two of the {} samples differ by {} deg of rotation or more "
        "(largest {:.3f} deg); {}",
        sample_count, options.min_pair_rotation_deg, s.max_rotation_rad * kRadToDeg, hint));
  }
  if (s.max_rotation_rad * kRadToDeg < options.min_rotation_deg) {
    throw DegenerateInputError(fmt::format(
        "too little rotation: the largest rotation between two samples is {:.2f} deg (expected at least {} deg); {}",
        s.max_rotation_rad * kRadToDeg, options.min_rotation_deg, hint));
  }
  if (s.axis_spread_rad * kRadToDeg < options.min_axis_spread_deg) {
    throw DegenerateInputError(fmt::format(
        "rotation about one axis only: the controller rotated about [{:.3f}, {:.3f}, {:.3f}] (in H) with the other "
        "axes spread by {:.2f} deg (expected at least {} deg); also rotate about an axis perpendicular to it",
        s.main_axis_H.x(), s.main_axis_H.y(), s.main_axis_H.z(), s.axis_spread_rad * kRadToDeg,
        options.min_axis_spread_deg));
  }
  return s;
}

}  // namespace camstick::handeye
