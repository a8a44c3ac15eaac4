#pragma once
// Seeded random draws for property tests: rotations uniform over SO(3), translations
// uniform in a box, tangent vectors with a chosen angle.
#include <random>

#include "core/geometry/se3.h"
#include "core/geometry/so3.h"

namespace camstick::testing {

inline Eigen::Vector3d random_unit_vector(std::mt19937_64& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::Vector3d v(n(rng), n(rng), n(rng));
  return v.normalized();
}

/// Rotation vector of angle uniform in [min, max] (rad) about a uniform axis.
inline Eigen::Vector3d random_rotation_vector(std::mt19937_64& rng, double min_angle, double max_angle) {
  std::uniform_real_distribution<double> u(min_angle, max_angle);
  return random_unit_vector(rng) * u(rng);
}

inline Pose random_pose(std::mt19937_64& rng, double max_translation_m = 2.0) {
  std::uniform_real_distribution<double> u(-max_translation_m, max_translation_m);
  Eigen::Quaterniond q = Eigen::Quaterniond::UnitRandom();
  // UnitRandom uses std::rand; derive the quaternion from rng instead, for reproducibility.
  std::normal_distribution<double> n(0.0, 1.0);
  q = Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized();
  return se3::from_tq(Eigen::Vector3d(u(rng), u(rng), u(rng)), q);
}

}  // namespace camstick::testing
