#pragma once
/// A controller sample turned into a measurement of the camera pose. With the hand-eye
/// transform X_i = T_Hi_C, a controller sample T_W_Hi measured as T_W_Hi * exp(xi) gives
///   T_W_Hi exp(xi) X_i = (T_W_Hi X_i) exp(Ad(X_i^-1) xi),
/// exactly, so the camera pose T_W_C = T_W_Hi * X_i carries the body-frame noise
/// Ad(X_i^-1) xi: the controller's rotation noise, times the lever arm from the
/// controller to the camera, becomes camera translation noise. The farther controller
/// therefore counts less. Covariances are of body-frame [rho (m); phi (rad)].
#include "core/fusion/options.h"
#include "core/geometry/types.h"
#include "core/stream/pose_sample.h"

namespace camstick::fusion {

struct CameraMeasurement {
  double t_s = 0.0;  ///< stamp (s)
  int device = 0;    ///< controller it came from (1 or 2)
  Pose T_W_C = Pose::Identity();
  Matrix6d covariance = Matrix6d::Identity();  ///< body-frame [rho; phi] of T_W_C (m^2, rad^2)
};

/// Covariance of the camera pose T_W_H * T_H_C given the body-frame covariance of T_W_H:
/// Ad(T_H_C^-1) covariance_H Ad(T_H_C^-1)^T.
Matrix6d propagate_to_camera(const Pose& T_H_C, const Matrix6d& covariance_H);

/// Diagonal body-frame covariance of the per-axis controller noise (m^2, rad^2).
Matrix6d controller_covariance(const ControllerNoise& noise);

/// The hand-eye transforms of both controllers and the noise assumed for samples that
/// carry no covariance of their own (a sample's own covariance is scaled by
/// noise.sample_covariance_scale).
class CameraMeasurementModel {
 public:
  CameraMeasurementModel(const Pose& T_H1_C, const Pose& T_H2_C, const ControllerNoise& noise);
  /// The camera measurement of a checked sample (device 1 or 2).
  CameraMeasurement convert(const PoseSample& sample) const;
  const Pose& T_H_C(int device) const { return T_H_C_[device - 1]; }

 private:
  Pose T_H_C_[2];
  Matrix6d adjoint_C_H_[2];        ///< Ad(T_H_C^-1)
  Matrix6d default_covariance_[2];  ///< the default noise propagated to the camera
  double sample_covariance_scale_ = 1.0;
};

}  // namespace camstick::fusion
