#include "sim/lighthouse/pose_solver.h"

#include <ceres/ceres.h>
#include <ceres/rotation.h>

#include <set>

#include "core/geometry/se3.h"
#include "core/geometry/so3.h"

namespace camstick::sim::lighthouse {
namespace {

/// One angle: parameters are a rotation vector and a translation of a body-frame
/// perturbation around the initial pose, T = T0 * exp-ish(dphi, drho) with
/// T = (R0 * Exp(dphi), t0 + R0 * drho); the first-order behaviour is the body-frame one.
struct AngleResidual {
  AngleResidual(const Pose& T_L_W, const Pose& T_W_H0, const Eigen::Vector3d& p_H, int axis, double measured,
                double sigma)
      : p_H_(p_H), axis_(axis), measured_(measured), inv_sigma_(1.0 / sigma) {
    const Pose T_L_H0 = T_L_W * T_W_H0;
    R_L_H0_ = T_L_H0.linear();
    t_L_H0_ = T_L_H0.translation();
  }
  template <typename T>
  bool operator()(const T* const dphi, const T* const drho, T* residual) const {
    const T p[3] = {T(p_H_.x()), T(p_H_.y()), T(p_H_.z())};
    T rotated[3];
    ceres::AngleAxisRotatePoint(dphi, p, rotated);  // Exp(dphi) p_H
    T q[3];
    for (int i = 0; i < 3; ++i) q[i] = rotated[i] + drho[i];  // body-frame point
    T p_L[3];
    for (int i = 0; i < 3; ++i) {
      p_L[i] = T(t_L_H0_[i]);
      for (int j = 0; j < 3; ++j) p_L[i] += T(R_L_H0_(i, j)) * q[j];
    }
    const T predicted = axis_ == 0 ? ceres::atan2(p_L[0], p_L[2]) : ceres::atan2(p_L[1], p_L[2]);
    residual[0] = (T(measured_) - predicted) * T(inv_sigma_);
    return true;
  }
  Eigen::Vector3d p_H_;
  int axis_;
  double measured_, inv_sigma_;
  Eigen::Matrix3d R_L_H0_;
  Eigen::Vector3d t_L_H0_;
};

}  // namespace

const char* to_string(SolveFailure failure) {
  switch (failure) {
    case SolveFailure::kTooFewDiodes: return "too_few_diodes";
    case SolveFailure::kNotConverged: return "not_converged";
    case SolveFailure::kBadFit: return "bad_fit";
    case SolveFailure::kSingular: return "singular";
  }
  return "unknown";
}

Eigen::Matrix<double, 1, 6> angle_jacobian(const Pose& T_W_H, const Pose& T_W_L, const Eigen::Vector3d& p_H, int axis) {
  const Pose T_L_H = T_W_L.inverse() * T_W_H;
  const Eigen::Vector3d p_L = T_L_H * p_H;
  // d p_L / d[rho; phi] for T_L_H exp([rho; phi]) p_H = R (p_H + rho + phi x p_H) + t.
  Eigen::Matrix<double, 3, 6> dp;
  dp.leftCols<3>() = T_L_H.linear();
  dp.rightCols<3>() = -T_L_H.linear() * so3::hat(p_H);
  const double a = axis == 0 ? p_L.x() : p_L.y(), z = p_L.z(), d = a * a + z * z;
  Eigen::RowVector3d dangle = Eigen::RowVector3d::Zero();
  dangle[axis] = z / d;
  dangle[2] = -a / d;
  return dangle * dp;
}

SolveResult solve_pose(const std::vector<SweepHit>& hits, const Constellation& constellation,
                       const std::vector<world::BaseStationConfig>& stations, const Pose& initial_T_W_H,
                       double sigma_rad, const SolverOptions& options, const HitMotion& motion) {
  SolveResult result;
  // Where each hit's diode is in H at the solved time (the motion within the cycle).
  std::vector<Eigen::Vector3d> p_H(hits.size());
  for (size_t k = 0; k < hits.size(); ++k) {
    const Eigen::Vector3d& p = constellation.diodes.at(hits[k].diode).p_H;
    p_H[k] = motion ? Eigen::Vector3d(motion(hits[k].t_s) * p) : p;
  }
  std::set<int> diodes, used_stations;
  for (const SweepHit& h : hits) {
    diodes.insert(h.diode);
    used_stations.insert(h.station);
  }
  if (static_cast<int>(diodes.size()) < options.min_diodes || hits.size() < 6) {
    result.failure = SolveFailure::kTooFewDiodes;
    return result;
  }
  double dphi[3] = {0, 0, 0}, drho[3] = {0, 0, 0};
  ceres::Problem::Options problem_options;
  problem_options.cost_function_ownership = ceres::TAKE_OWNERSHIP;
  ceres::Problem problem(problem_options);
  for (size_t k = 0; k < hits.size(); ++k) {
    const SweepHit& h = hits[k];
    const Pose T_L_W = stations.at(h.station).T_W_L.inverse();
    auto* cost = new ceres::AutoDiffCostFunction<AngleResidual, 1, 3, 3>(
        new AngleResidual(T_L_W, initial_T_W_H, p_H[k], h.axis, h.angle_rad, sigma_rad));
    problem.AddResidualBlock(cost, nullptr, dphi, drho);
  }
  ceres::Solver::Options solver_options;
  solver_options.linear_solver_type = ceres::DENSE_QR;
  solver_options.max_num_iterations = options.max_iterations;
  // Converged when the whitened cost changes by less than 1e-10 of itself or a step is
  // below 1e-12 of the parameters (1e-14 m / rad here): far below any noise.
  solver_options.function_tolerance = 1e-10;
  solver_options.gradient_tolerance = 1e-16;
  solver_options.parameter_tolerance = 1e-12;
  solver_options.num_threads = 1;
  solver_options.logging_type = ceres::SILENT;
  ceres::Solver::Summary summary;
  ceres::Solve(solver_options, &problem, &summary);
  // A usable solution that ran out of iterations is judged by its fit below.
  if (!summary.IsSolutionUsable()) {
    result.failure = SolveFailure::kNotConverged;
    return result;
  }
  PoseSolution s;
  const Eigen::Vector3d phi(dphi[0], dphi[1], dphi[2]), rho(drho[0], drho[1], drho[2]);
  s.T_W_H = initial_T_W_H;
  s.T_W_H.linear() = so3::project_to_rotation(initial_T_W_H.linear() * so3::exp(phi));
  s.T_W_H.translation() = initial_T_W_H * rho;
  s.residuals = static_cast<int>(hits.size());
  s.diodes = static_cast<int>(diodes.size());
  s.stations = static_cast<int>(used_stations.size());
  s.cost = summary.final_cost;
  if (2.0 * s.cost / s.residuals > options.max_cost_per_residual) {
    result.failure = SolveFailure::kBadFit;
    return result;
  }
  Eigen::Matrix<double, 6, 6> information = Eigen::Matrix<double, 6, 6>::Zero();
  for (size_t k = 0; k < hits.size(); ++k) {
    const SweepHit& h = hits[k];
    const Eigen::Matrix<double, 1, 6> J =
        angle_jacobian(s.T_W_H, stations.at(h.station).T_W_L, p_H[k], h.axis) / sigma_rad;
    information += J.transpose() * J;
  }
  const Eigen::LDLT<Matrix6d> ldlt(information);
  const double smallest = information.selfadjointView<Eigen::Lower>().eigenvalues().minCoeff();
  if (ldlt.info() != Eigen::Success || !(smallest > 1e-6 * information.diagonal().maxCoeff()) || !(smallest > 0.0)) {
    result.failure = SolveFailure::kSingular;
    return result;
  }
  s.covariance = ldlt.solve(Matrix6d::Identity());
  s.covariance = 0.5 * (s.covariance + s.covariance.transpose()).eval();
  if (!s.covariance.allFinite()) {
    result.failure = SolveFailure::kSingular;
    return result;
  }
  result.solution = s;
  return result;
}

}  // namespace camstick::sim::lighthouse
