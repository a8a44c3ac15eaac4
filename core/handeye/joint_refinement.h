#pragma once
/// Joint nonlinear refinement of both hand-eye transforms and the target in the world
/// over all samples: for sample i and controller k, T_W_Hk,i * X_k * T_C_B,i = T_W_B.
/// The residual of controller k is e_k = [t; 2 vec(q)] of
/// T_err = T_W_B^-1 T_W_Hk X_k T_C_B (in B: m and rad). With body-frame noise on the
/// controller (xi_H) and on the target observation (xi_B),
/// e_k ~= Ad((X_k T_C_B)^-1) xi_H,k + xi_B, so the two controllers' residuals of one sample
/// share xi_B; both are whitened together (12 x 12, from the stated noise sigmas at the
/// initial estimate, the controller part scaled by the sample's interpolation variance), so the cost is a chi-square
/// and the covariance of the result is meaningful. Ceres with ProductManifold<EuclideanManifold<3>,
/// EigenQuaternionManifold> per pose, a robust loss on each sample, and ceres::Covariance for the 18 x 18 covariance of
/// [X_1; X_2; T_W_B], each in its own body frame, tangent [rho (m); phi (rad)], scaled by the a-posteriori variance
/// factor chi2 / dof.
#include <string>
#include <vector>

#include "core/handeye/sample.h"

namespace camstick::handeye {

struct JointOptions {
  /// "huber", "cauchy" or "none", on the squared norm of each sample's whitened
  /// 12-vector.
  std::string robust_loss = "huber";
  /// Where the loss leaves the quadratic (whitened units). sqrt(chi2_12 at 0.99) = 5.12:
  /// 99 % of inlier samples stay in the quadratic region.
  double robust_scale = 5.12;
  /// Noise assumed for the whitening (per axis): tracker and target observation. The
  /// defaults are the paper's (1 mm, 0.1 deg each).
  double tracker_translation_sigma_m = 0.001;
  double tracker_rotation_sigma_deg = 0.1;
  double vision_translation_sigma_m = 0.001;
  double vision_rotation_sigma_deg = 0.1;
  int max_iterations = 100;
  /// Throws InputError naming the field when a value is out of range.
  void validate() const;
};

struct JointResult {
  Pose T_H1_C = Pose::Identity(), T_H2_C = Pose::Identity(), T_W_B = Pose::Identity();  ///< (m)
  /// Covariance of [X_1; X_2; T_W_B] (body frames, [rho; phi] each; m^2, rad^2).
  Eigen::Matrix<double, 18, 18> covariance = Eigen::Matrix<double, 18, 18>::Zero();
  long samples = 0;
  long outliers = 0;          ///< samples whose whitened norm exceeds robust_scale
  double chi2_per_dof = 0.0;  ///< sum of squared whitened residuals / (12 n - 18)
  int iterations = 0;
  bool converged = false;
  /// RMS of the unwhitened residuals per controller: translation (m), rotation (rad).
  double rms_translation_m[2] = {0.0, 0.0};
  double rms_rotation_rad[2] = {0.0, 0.0};

  Matrix6d covariance_H1_C() const { return covariance.block<6, 6>(0, 0); }
  Matrix6d covariance_H2_C() const { return covariance.block<6, 6>(6, 6); }
  Matrix6d covariance_W_B() const { return covariance.block<6, 6>(12, 12); }
};

/// Refines from initial X_1, X_2 (T_W_B starts at the mean of T_W_H1 X_1 T_C_B).
/// Needs at least 3 samples (InputError); DegenerateInputError when the covariance is
/// rank deficient (the motion does not determine the unknowns).
JointResult refine_jointly(const std::vector<HandEyeSample>& samples, const Pose& X_1, const Pose& X_2,
                           const JointOptions& options);

}  // namespace camstick::handeye
