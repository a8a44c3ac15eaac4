#include "core/handeye/marginal_covariance.h"

#include <ceres/crs_matrix.h>

#include <Eigen/Eigenvalues>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

namespace camstick::handeye {

std::optional<Eigen::MatrixXd> marginal_covariance(ceres::Problem& problem, const std::vector<double*>& wanted,
                                                   const std::vector<double*>& others,
                                                   double min_relative_eigenvalue) {
  ceres::Problem::EvaluateOptions evaluate;
  evaluate.parameter_blocks = wanted;
  evaluate.parameter_blocks.insert(evaluate.parameter_blocks.end(), others.begin(), others.end());
  evaluate.apply_loss_function = true;
  evaluate.num_threads = 1;
  int n_wanted = 0;
  for (double* block : wanted) n_wanted += problem.ParameterBlockTangentSize(block);
  ceres::CRSMatrix crs;
  problem.Evaluate(evaluate, nullptr, nullptr, nullptr, &crs);
  const Eigen::Map<const Eigen::SparseMatrix<double, Eigen::RowMajor, int>> J(
      crs.num_rows, crs.num_cols, static_cast<int>(crs.values.size()), crs.rows.data(), crs.cols.data(),
      crs.values.data());
  const Eigen::SparseMatrix<double> H = Eigen::SparseMatrix<double>(J.transpose()) * J;
  const int n_others = crs.num_cols - n_wanted;
  Eigen::MatrixXd schur = Eigen::MatrixXd(H.block(0, 0, n_wanted, n_wanted));
  if (n_others > 0) {
    const Eigen::SparseMatrix<double> H_oo = H.block(n_wanted, n_wanted, n_others, n_others);
    const Eigen::MatrixXd H_ow = Eigen::MatrixXd(H.block(n_wanted, 0, n_others, n_wanted));
    const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(H_oo);
    if (ldlt.info() != Eigen::Success || !(ldlt.vectorD().minCoeff() > 0.0)) return std::nullopt;
    schur -= H_ow.transpose() * ldlt.solve(H_ow);
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(0.5 * (schur + schur.transpose()));
  const Eigen::VectorXd& lambda = eigen.eigenvalues();
  if (!(lambda.minCoeff() > min_relative_eigenvalue * lambda.maxCoeff())) return std::nullopt;
  return Eigen::MatrixXd(eigen.eigenvectors() * lambda.cwiseInverse().asDiagonal() * eigen.eigenvectors().transpose());
}

}  // namespace camstick::handeye
