#include "core/fusion/camera_measurement.h"

#include "core/geometry/se3.h"

namespace camstick::fusion {

Matrix6d propagate_to_camera(const Pose& T_H_C, const Matrix6d& covariance_H) {
  const Matrix6d A = se3::adjoint(T_H_C.inverse());
  return A * covariance_H * A.transpose();
}

Matrix6d controller_covariance(const ControllerNoise& noise) {
  Vector6d variances;
  const double t2 = noise.translation_sigma_m * noise.translation_sigma_m;
  const double r2 = noise.rotation_sigma_rad * noise.rotation_sigma_rad;
  variances << t2, t2, t2, r2, r2, r2;
  return variances.asDiagonal();
}

CameraMeasurementModel::CameraMeasurementModel(const Pose& T_H1_C, const Pose& T_H2_C,
                                               const ControllerNoise& noise)
    : T_H_C_{T_H1_C, T_H2_C}, sample_covariance_scale_(noise.sample_covariance_scale) {
  const Matrix6d covariance_H = controller_covariance(noise);
  for (int i = 0; i < 2; ++i) {
    adjoint_C_H_[i] = se3::adjoint(T_H_C_[i].inverse());
    default_covariance_[i] = adjoint_C_H_[i] * covariance_H * adjoint_C_H_[i].transpose();
  }
}

CameraMeasurement CameraMeasurementModel::convert(const PoseSample& sample) const {
  const int i = sample.device - 1;
  CameraMeasurement z;
  z.t_s = sample.t_s;
  z.device = sample.device;
  z.T_W_C = sample.T_W_H * T_H_C_[i];
  z.covariance = sample.covariance
                     ? Matrix6d(sample_covariance_scale_ * adjoint_C_H_[i] * *sample.covariance *
                                adjoint_C_H_[i].transpose())
                     : default_covariance_[i];
  return z;
}

}  // namespace camstick::fusion
