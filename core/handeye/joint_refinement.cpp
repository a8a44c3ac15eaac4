#include "core/units.h"
#include "core/handeye/joint_refinement.h"

#include <ceres/ceres.h>
#include <fmt/format.h>

#include <Eigen/Cholesky>
#include <cmath>
#include <memory>

#include "core/errors.h"
#include "core/handeye/ceres_pose.h"
#include "core/geometry/pose_ops.h"
#include "core/geometry/se3.h"
#include "core/geometry/so3.h"

namespace camstick::handeye {
namespace {

constexpr double kDegToRad = units::kRadPerDeg;
using Matrix12d = Eigen::Matrix<double, 12, 12>;

/// e = [t; 2 vec(q)] of T_W_B^-1 T_W_H X T_C_B (in B).
template <typename T>
Eigen::Matrix<T, 6, 1> chain_error(const T* X, const T* W_B, const Eigen::Quaterniond& q_W_H,
                                   const Eigen::Vector3d& t_W_H, const Eigen::Quaterniond& q_C_B,
                                   const Eigen::Vector3d& t_C_B) {
  const Eigen::Map<const Eigen::Matrix<T, 3, 1>> t_H_C(X), t_W_B(W_B);
  const Eigen::Map<const Eigen::Quaternion<T>> q_H_C(X + 3), q_W_B(W_B + 3);
  const Eigen::Quaternion<T> q_W_C = q_W_H.cast<T>() * q_H_C;
  const Eigen::Matrix<T, 3, 1> t_W_C = q_W_H.cast<T>() * t_H_C + t_W_H.cast<T>();
  const Eigen::Quaternion<T> q_chain = q_W_C * q_C_B.cast<T>();
  const Eigen::Matrix<T, 3, 1> t_chain = q_W_C * t_C_B.cast<T>() + t_W_C;
  return small_pose_vector<T>(q_W_B.conjugate() * (t_chain - t_W_B), q_W_B.conjugate() * q_chain);
}

struct SampleResidual {
  Eigen::Quaterniond q_W_H[2], q_C_B;
  Eigen::Vector3d t_W_H[2], t_C_B;
  Matrix12d whitening;  ///< L^-1 for the residual covariance L L^T

  SampleResidual(const HandEyeSample& s, const Matrix12d& W) : whitening(W) {
    q_W_H[0] = Eigen::Quaterniond(s.T_W_H1.linear()).normalized();
    q_W_H[1] = Eigen::Quaterniond(s.T_W_H2.linear()).normalized();
    t_W_H[0] = s.T_W_H1.translation();
    t_W_H[1] = s.T_W_H2.translation();
    q_C_B = Eigen::Quaterniond(s.T_C_B.linear()).normalized();
    t_C_B = s.T_C_B.translation();
  }

  template <typename T>
  Eigen::Matrix<T, 12, 1> raw(const T* X_1, const T* X_2, const T* W_B) const {
    Eigen::Matrix<T, 12, 1> e;
    e.template head<6>() = chain_error(X_1, W_B, q_W_H[0], t_W_H[0], q_C_B, t_C_B);
    e.template tail<6>() = chain_error(X_2, W_B, q_W_H[1], t_W_H[1], q_C_B, t_C_B);
    return e;
  }

  template <typename T>
  bool operator()(const T* X_1, const T* X_2, const T* W_B, T* residual) const {
    Eigen::Map<Eigen::Matrix<T, 12, 1>> r(residual);
    r = whitening.cast<T>() * raw(X_1, X_2, W_B);
    return true;
  }
};

/// L^-1 of the covariance of [e_1; e_2] for one sample at the current estimate.
Matrix12d whitening(const HandEyeSample& s, const Pose& X_1, const Pose& X_2, const Matrix6d& Sigma_H,
                    const Matrix6d& Sigma_B) {
  const Matrix6d A_1 = se3::adjoint((X_1 * s.T_C_B).inverse());
  const Matrix6d A_2 = se3::adjoint((X_2 * s.T_C_B).inverse());
  Matrix12d Sigma;
  Sigma.block<6, 6>(0, 0) = s.variance_scale_H1 * A_1 * Sigma_H * A_1.transpose() + Sigma_B;
  Sigma.block<6, 6>(6, 6) = s.variance_scale_H2 * A_2 * Sigma_H * A_2.transpose() + Sigma_B;
  Sigma.block<6, 6>(0, 6) = Sigma_B;
  Sigma.block<6, 6>(6, 0) = Sigma_B;
  const Eigen::LLT<Matrix12d> llt(Sigma);
  return llt.matrixL().solve(Matrix12d::Identity());
}

void check_positive(const char* field, double value) {
  if (!(value > 0.0) || !std::isfinite(value)) {
    throw InputError(fmt::format("calibration.joint_refinement.{} = {} (expected a finite value > 0)", field, value));
  }
}

}  // namespace

void JointOptions::validate() const {
  if (robust_loss != "huber" && robust_loss != "cauchy" && robust_loss != "none") {
    throw InputError(fmt::format("calibration.joint_refinement.robust_loss = '{}' (expected huber, cauchy or none)",
                                 robust_loss));
  }
  check_positive("robust_scale", robust_scale);
  check_positive("tracker_translation_sigma_m", tracker_translation_sigma_m);
  check_positive("tracker_rotation_sigma_deg", tracker_rotation_sigma_deg);
  check_positive("vision_translation_sigma_m", vision_translation_sigma_m);
  check_positive("vision_rotation_sigma_deg", vision_rotation_sigma_deg);
  if (max_iterations < 1) {
    throw InputError(fmt::format("calibration.joint_refinement.max_iterations = {} (expected at least 1)",
                                 max_iterations));
  }
}

JointResult refine_jointly(const std::vector<HandEyeSample>& samples, const Pose& X_1, const Pose& X_2,
                           const JointOptions& options) {
  options.validate();
  if (samples.size() < 3) {
    throw InputError(fmt::format("joint refinement: {} samples (expected at least 3)", samples.size()));
  }
  std::vector<Pose> T_W_B_seen;
  T_W_B_seen.reserve(samples.size());
  for (const HandEyeSample& s : samples) T_W_B_seen.push_back(s.T_W_H1 * X_1 * s.T_C_B);
  PoseBlock x_1(X_1), x_2(X_2), w_b(mean(T_W_B_seen));

  const Matrix6d Sigma_H =
      per_axis_covariance(options.tracker_translation_sigma_m, options.tracker_rotation_sigma_deg * kDegToRad);
  const Matrix6d Sigma_B =
      per_axis_covariance(options.vision_translation_sigma_m, options.vision_rotation_sigma_deg * kDegToRad);

  std::unique_ptr<ceres::LossFunction> loss;
  if (options.robust_loss == "huber") loss = std::make_unique<ceres::HuberLoss>(options.robust_scale);
  if (options.robust_loss == "cauchy") loss = std::make_unique<ceres::CauchyLoss>(options.robust_scale);
  ceres::Problem::Options problem_options;
  problem_options.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  ceres::Problem problem(problem_options);
  std::vector<const SampleResidual*> residuals;
  residuals.reserve(samples.size());
  for (const HandEyeSample& s : samples) {
    auto* functor = new SampleResidual(s, whitening(s, X_1, X_2, Sigma_H, Sigma_B));
    residuals.push_back(functor);
    problem.AddResidualBlock(new ceres::AutoDiffCostFunction<SampleResidual, 12, 7, 7, 7>(functor), loss.get(),
                             x_1.values, x_2.values, w_b.values);
  }
  for (double* block : {x_1.values, x_2.values, w_b.values}) problem.SetManifold(block, new PoseManifold);

  ceres::Solver::Options solver_options;
  solver_options.linear_solver_type = ceres::DENSE_QR;
  solver_options.num_threads = 1;
  solver_options.max_num_iterations = options.max_iterations;
  solver_options.logging_type = ceres::SILENT;
  solver_options.function_tolerance = 1e-12;
  solver_options.parameter_tolerance = 1e-12;
  ceres::Solver::Summary summary;
  ceres::Solve(solver_options, &problem, &summary);

  JointResult out;
  out.T_H1_C = x_1.pose();
  out.T_H2_C = x_2.pose();
  out.T_W_B = w_b.pose();
  out.samples = static_cast<long>(samples.size());
  out.iterations = static_cast<int>(summary.iterations.size());
  out.converged = summary.termination_type == ceres::CONVERGENCE;

  double chi2 = 0.0;
  double translation_sq[2] = {0.0, 0.0}, rotation_sq[2] = {0.0, 0.0};
  for (const SampleResidual* r : residuals) {
    const Eigen::Matrix<double, 12, 1> e = r->raw(x_1.values, x_2.values, w_b.values);
    const double whitened_sq = (r->whitening * e).squaredNorm();
    chi2 += whitened_sq;
    if (loss && whitened_sq > options.robust_scale * options.robust_scale) ++out.outliers;
    for (int k = 0; k < 2; ++k) {
      translation_sq[k] += e.segment<3>(6 * k).squaredNorm();
      rotation_sq[k] += e.segment<3>(6 * k + 3).squaredNorm();
    }
  }
  const double n = static_cast<double>(samples.size());
  out.chi2_per_dof = chi2 / (12.0 * n - 18.0);
  for (int k = 0; k < 2; ++k) {
    out.rms_translation_m[k] = std::sqrt(translation_sq[k] / n);
    out.rms_rotation_rad[k] = std::sqrt(rotation_sq[k] / n);
  }

  ceres::Covariance::Options covariance_options;
  covariance_options.algorithm_type = ceres::DENSE_SVD;
  covariance_options.num_threads = 1;
  ceres::Covariance covariance(covariance_options);
  const std::vector<const double*> blocks = {x_1.values, x_2.values, w_b.values};
  std::vector<std::pair<const double*, const double*>> block_pairs;
  for (size_t a = 0; a < blocks.size(); ++a) {
    for (size_t b = a; b < blocks.size(); ++b) block_pairs.emplace_back(blocks[a], blocks[b]);
  }
  if (!covariance.Compute(block_pairs, &problem)) {
    throw DegenerateInputError(
        "joint hand-eye refinement: the covariance is rank deficient, so the samples do not determine X_1, X_2 "
        "and T_W_B; rotate the camera about at least two non-parallel axes while it keeps the target in view");
  }
  Eigen::Matrix<double, 18, 18, Eigen::RowMajor> tangent;
  covariance.GetCovarianceMatrixInTangentSpace(blocks, tangent.data());
  Eigen::Matrix<double, 18, 18> J = Eigen::Matrix<double, 18, 18>::Zero();
  const Pose poses[3] = {out.T_H1_C, out.T_H2_C, out.T_W_B};
  for (int k = 0; k < 3; ++k) J.block<6, 6>(6 * k, 6 * k) = tangent_to_body(poses[k]);
  out.covariance = out.chi2_per_dof * J * tangent * J.transpose();
  return out;
}

}  // namespace camstick::handeye
