#pragma once
/// The open lighthouse pose solver: the controller pose T_W_H that best explains the
/// sweep angles of its visible diodes, by nonlinear least squares (Ceres, Levenberg-
/// Marquardt) over every station that saw it; one station is enough when it sees four
/// or more diodes in both sweeps. Each angle residual is (measured - predicted) / sigma
/// with the predicted angle from sweep_model.h. The covariance is (J^T J)^-1 of the
/// whitened residuals at the solution, for a body-frame perturbation
/// T_W_H_true = T_W_H exp([rho (m); phi (rad)]).
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "sim/lighthouse/constellation.h"
#include "sim/lighthouse/sweep_model.h"

namespace camstick::sim::lighthouse {

struct SolverOptions {
  int min_diodes = 4;            ///< distinct diodes needed (fewer leave P3P ambiguities)
  int max_iterations = 50;
  /// A solution whose whitened cost per residual exceeds this is rejected as wrong
  /// (a wrong local minimum from a poor initial guess).
  double max_cost_per_residual = 25.0;
};

struct PoseSolution {
  Pose T_W_H = Pose::Identity();
  Matrix6d covariance = Matrix6d::Identity();  ///< body-frame [rho; phi] (m^2, rad^2)
  int residuals = 0;
  int diodes = 0;
  int stations = 0;
  double cost = 0.0;  ///< 0.5 * sum of squared whitened residuals
};

/// Why a solve gave no pose.
enum class SolveFailure { kTooFewDiodes, kNotConverged, kBadFit, kSingular };
const char* to_string(SolveFailure failure);

struct SolveResult {
  std::optional<PoseSolution> solution;
  SolveFailure failure = SolveFailure::kTooFewDiodes;
};

/// The controller's motion within a sweep cycle: T_H_Ht, the pose at time t (s) in the
/// frame H of the solved pose. A tracker knows it from its IMU; without it (empty) every
/// hit is taken as if all sweeps of the cycle were simultaneous.
using HitMotion = std::function<Pose(double t_s)>;

/// Solves from `hits` (angles of `constellation`'s diodes, stations of `stations`),
/// starting at `initial_T_W_H`; sigma_rad is the angle noise of one hit. With `motion`,
/// a hit at time t is predicted from the diode at T_W_H T_H_Ht p_H, so T_W_H is the pose
/// at the time motion() refers to.
SolveResult solve_pose(const std::vector<SweepHit>& hits, const Constellation& constellation,
                       const std::vector<world::BaseStationConfig>& stations, const Pose& initial_T_W_H,
                       double sigma_rad, const SolverOptions& options = {}, const HitMotion& motion = {});

/// The 1x6 Jacobian of one hit's angle with respect to a body-frame perturbation of
/// T_W_H (for the covariance and the tests).
Eigen::Matrix<double, 1, 6> angle_jacobian(const Pose& T_W_H, const Pose& T_W_L, const Eigen::Vector3d& p_H, int axis);

}  // namespace camstick::sim::lighthouse
