#pragma once
/// The covariance of some parameter blocks of a solved least-squares problem with the
/// others marginalised out: the inverse of the Schur complement of the Gauss-Newton
/// information J^T J (J the problem's Jacobian at its current values, in each block's
/// tangent space, with the loss functions applied) onto the blocks asked for. It is what
/// ceres::Covariance gives for those blocks; this one eliminates the other blocks by a
/// sparse LDL^T (Eigen's, single-threaded, so the same bits on every run) and suits
/// problems whose other blocks form a band (a trajectory), however long.
///
/// Included by .cpp files only: it pulls in Ceres.
#include <ceres/problem.h>

#include <Eigen/Core>
#include <optional>
#include <vector>

namespace camstick::handeye {

/// The covariance of `wanted` (in order, each in its tangent space; size the sum of their
/// tangent sizes) with `others` marginalised; every block of the problem that is not
/// constant must be in one of the lists. Nothing when the information is rank deficient:
/// an eigenvalue of the Schur complement below `min_relative_eigenvalue` of its largest,
/// or a non-positive pivot among the others.
std::optional<Eigen::MatrixXd> marginal_covariance(ceres::Problem& problem, const std::vector<double*>& wanted,
                                                   const std::vector<double*>& others,
                                                   double min_relative_eigenvalue = 1e-12);

}  // namespace camstick::handeye
