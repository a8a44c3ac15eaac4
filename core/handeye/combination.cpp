#include "core/handeye/combination.h"

#include <ceres/ceres.h>
#include <fmt/format.h>

#include <cmath>

#include "core/errors.h"
#include "core/geometry/se3.h"
#include "core/geometry/so3.h"

namespace camstick::handeye {
namespace {

using PoseManifold = ceres::ProductManifold<ceres::EuclideanManifold<3>, ceres::EigenQuaternionManifold>;

struct PoseResidual {
  Eigen::Vector3d t_k;
  Eigen::Quaterniond q_k;

  template <typename T>
  bool operator()(const T* pose, T* residual) const {
    const Eigen::Map<const Eigen::Matrix<T, 3, 1>> t(pose);
    const Eigen::Map<const Eigen::Quaternion<T>> q(pose + 3);
    Eigen::Map<Eigen::Matrix<T, 6, 1>> r(residual);
    r.template head<3>() = t - t_k.cast<T>();
    Eigen::Quaternion<T> dq = q_k.conjugate().cast<T>() * q;
    // q and -q are one rotation; the residual takes the short way.
    const T sign = dq.w() < T(0) ? T(-2) : T(2);
    r.template tail<3>() = sign * dq.vec();
    return true;
  }
};

}  // namespace

CombinedPose combine_poses(const std::vector<Pose>& poses) {
  if (poses.empty()) throw InputError("combine_poses: no poses (expected at least one hand-eye result)");
  for (size_t k = 0; k < poses.size(); ++k) {
    if (!poses[k].matrix().allFinite()) {
      throw InputError(fmt::format("combine_poses: pose {} has non-finite entries (expected finite poses)", k));
    }
  }
  double parameters[7];
  Eigen::Map<Eigen::Vector3d>{parameters} = poses.front().translation();
  Eigen::Map<Eigen::Quaterniond>{parameters + 3} = Eigen::Quaterniond(poses.front().linear()).normalized();

  ceres::Problem::Options problem_options;
  problem_options.manifold_ownership = ceres::TAKE_OWNERSHIP;
  ceres::Problem problem(problem_options);
  for (const Pose& pose : poses) {
    auto* cost = new ceres::AutoDiffCostFunction<PoseResidual, 6, 7>(
        new PoseResidual{pose.translation(), Eigen::Quaterniond(pose.linear()).normalized()});
    problem.AddResidualBlock(cost, nullptr, parameters);
  }
  problem.SetManifold(parameters, new PoseManifold);
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::DENSE_QR;
  options.num_threads = 1;
  options.logging_type = ceres::SILENT;
  options.function_tolerance = 1e-14;
  options.gradient_tolerance = 1e-14;
  options.parameter_tolerance = 1e-14;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);

  CombinedPose out;
  out.count = static_cast<long>(poses.size());
  out.T = se3::from_tq(Eigen::Map<const Eigen::Vector3d>(parameters),
                       Eigen::Quaterniond(Eigen::Map<const Eigen::Quaterniond>(parameters + 3)));
  Matrix6d scatter = Matrix6d::Zero();
  double translation_sq = 0.0, rotation_sq = 0.0;
  const Eigen::Matrix3d R_T = out.T.linear().transpose();
  for (const Pose& pose : poses) {
    Vector6d xi;
    xi.head<3>() = R_T * (pose.translation() - out.T.translation());
    xi.tail<3>() = so3::log(R_T * pose.linear());
    scatter += xi * xi.transpose();
    translation_sq += xi.head<3>().squaredNorm();
    rotation_sq += xi.tail<3>().squaredNorm();
  }
  const double n = static_cast<double>(poses.size());
  out.translation_spread_m = std::sqrt(translation_sq / n);
  out.rotation_spread_rad = std::sqrt(rotation_sq / n);
  if (poses.size() >= 2) out.covariance = scatter / ((n - 1.0) * n);
  return out;
}

}  // namespace camstick::handeye
