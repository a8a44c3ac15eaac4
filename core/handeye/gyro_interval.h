#pragma once
/// The rotation a gyroscope measures between two times: each sample's rate held until the
/// next sample (zero-order hold), integrated as R_I(t_a)^T R_I(t_b) = prod exp(omega_j dt_j),
/// with the first-order effect of a constant bias b (the rate read is omega + b):
/// delta(b) = delta(0) exp(J_bias b) (Forster et al.'s preintegration, rotation part).
/// Times in s on the tracking clock, rates in rad/s, rotations in rad.
#include <optional>
#include <vector>

#include <Eigen/Geometry>

#include "core/stream/imu_sample.h"

namespace camstick::handeye {

struct GyroInterval {
  Eigen::Quaterniond delta = Eigen::Quaterniond::Identity();  ///< R_I(t_a)^T R_I(t_b) at bias 0
  Eigen::Matrix3d J_bias = Eigen::Matrix3d::Zero();           ///< d log / d b (s)
  double duration_s = 0.0;                                    ///< t_b - t_a
  long samples = 0;  ///< samples whose hold interval overlaps [t_a, t_b)
  size_t first_sample = 0;  ///< index of the first of them in the stream
};

/// The interval [t_a, t_b) of `samples` (time order, one device). Nothing when no sample
/// is at or before t_a, none at or after t_b, or two consecutive samples inside are more
/// than max_sample_gap_s apart (s).
std::optional<GyroInterval> integrate_gyro(const std::vector<ImuSample>& samples, double t_a, double t_b,
                                           double max_sample_gap_s);

}  // namespace camstick::handeye
