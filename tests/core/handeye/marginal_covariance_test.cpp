// The marginal covariance (core/handeye/marginal_covariance.h) against ceres::Covariance on
// a small problem with a pose manifold, a chain of nuisance blocks and a robust loss.
#include "core/handeye/marginal_covariance.h"

#include <ceres/ceres.h>
#include <gtest/gtest.h>

#include <array>
#include <random>

#include "core/handeye/ceres_pose.h"

namespace camstick::handeye {
namespace {

/// A point p_i (3) seen from a pose T (7): r = T * p_i - z_i, and p_i - p_i-1 - s ~ small.
struct Seen {
  Eigen::Vector3d z;
  template <typename T>
  bool operator()(const T* pose, const T* point, T* r) const {
    const Eigen::Map<const Eigen::Matrix<T, 3, 1>> t(pose), p(point);
    const Eigen::Map<const Eigen::Quaternion<T>> q(pose + 3);
    const Eigen::Matrix<T, 3, 1> e = q * p + t - z.cast<T>();
    for (int i = 0; i < 3; ++i) r[i] = e[i];
    return true;
  }
};
struct Step {
  Eigen::Vector3d s;
  template <typename T>
  bool operator()(const T* a, const T* b, const T* offset, T* r) const {
    for (int i = 0; i < 3; ++i) r[i] = T(10.0) * (b[i] - a[i] - T(s[i]) - offset[0]);
    return true;
  }
};

/// The first point near the origin: fixes the translation the other residuals leave free.
struct Anchor {
  template <typename T>
  bool operator()(const T* p, T* r) const {
    for (int i = 0; i < 3; ++i) r[i] = T(3.0) * p[i];
    return true;
  }
};

TEST(MarginalCovariance, EqualsCeresCovariance) {
  std::mt19937_64 rng(3);
  std::normal_distribution<double> n(0.0, 1.0);
  PoseBlock pose(se3::from_tq(Eigen::Vector3d(0.1, -0.2, 0.3), Eigen::Quaterniond(0.9, 0.1, -0.2, 0.3)));
  double offset = 0.05;
  std::vector<std::array<double, 3>> points(40);
  ceres::HuberLoss loss(2.0);
  ceres::Problem::Options keep_loss;
  keep_loss.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  ceres::Problem problem(keep_loss);
  problem.AddParameterBlock(pose.values, 7, new PoseManifold);
  for (size_t i = 0; i < points.size(); ++i) {
    for (double& x : points[i]) x = n(rng);
    problem.AddResidualBlock(new ceres::AutoDiffCostFunction<Seen, 3, 7, 3>(
                                 new Seen{Eigen::Vector3d(n(rng), n(rng), n(rng)) * 3.0}),
                             i % 7 == 0 ? &loss : nullptr, pose.values, points[i].data());
    if (i > 0) {
      problem.AddResidualBlock(new ceres::AutoDiffCostFunction<Step, 3, 3, 3, 1>(
                                   new Step{Eigen::Vector3d(n(rng), n(rng), n(rng))}),
                               nullptr, points[i - 1].data(), points[i].data(), &offset);
    }
  }
  problem.AddResidualBlock(new ceres::AutoDiffCostFunction<Anchor, 3, 3>(new Anchor), nullptr, points[0].data());
  ceres::Solver::Options solve;
  solve.max_num_iterations = 5;  // any point will do; near the optimum as a caller has it
  ceres::Solver::Summary summary;
  ceres::Solve(solve, &problem, &summary);
  std::vector<double*> others;
  for (auto& p : points) others.push_back(p.data());
  const auto ours = marginal_covariance(problem, {pose.values, &offset}, others);
  ASSERT_TRUE(ours);
  ceres::Covariance::Options options;
  options.algorithm_type = ceres::DENSE_SVD;
  ceres::Covariance covariance(options);
  const std::vector<const double*> blocks = {pose.values, &offset};
  ASSERT_TRUE(covariance.Compute({{pose.values, pose.values}, {pose.values, &offset}, {&offset, &offset}}, &problem));
  Eigen::Matrix<double, 7, 7, Eigen::RowMajor> theirs;
  covariance.GetCovarianceMatrixInTangentSpace(blocks, theirs.data());
  EXPECT_LT((*ours - theirs).cwiseAbs().maxCoeff(), 1e-9 * theirs.cwiseAbs().maxCoeff());
}

/// x + y = 3 determines neither x nor y.
struct Sum {
  template <typename T>
  bool operator()(const T* x, const T* y, T* r) const {
    r[0] = x[0] + y[0] - T(3.0);
    return true;
  }
};

TEST(MarginalCovariance, SaysWhenABlockIsNotDetermined) {
  double a[1] = {1.0}, b[1] = {2.0};
  ceres::Problem problem;
  problem.AddResidualBlock(new ceres::AutoDiffCostFunction<Sum, 1, 1, 1>(new Sum), nullptr, a, b);
  EXPECT_FALSE(marginal_covariance(problem, {a}, {b}));
}

}  // namespace
}  // namespace camstick::handeye
