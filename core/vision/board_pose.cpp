#include "core/vision/board_pose.h"

#include <ceres/ceres.h>
#include <ceres/rotation.h>
#include <fmt/format.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include <opencv2/calib3d.hpp>

#include "core/camera/fisheye_projection.h"
#include "core/errors.h"
#include "core/vision/least_squares.h"
#include "core/vision/pose_perturbation.h"

namespace camstick::vision {

void BoardPoseOptions::validate(const std::string& context) const {
  if (min_markers < 1)
    throw InputError(fmt::format("{}: board.min_markers is {} (expected >= 1)", context, min_markers));
  if (!(max_rms_px > 0.0))
    throw InputError(fmt::format("{}: board.max_rms_px is {} (expected > 0)", context, max_rms_px));
  if (!(max_marker_incidence_deg > 0.0 && max_marker_incidence_deg <= 90.0)) {
    throw InputError(fmt::format("{}: board.max_marker_incidence_deg is {} (expected in (0, 90])", context,
                                 max_marker_incidence_deg));
  }
  if (!(marker_outlier_px >= 0.0)) {
    throw InputError(fmt::format("{}: board.marker_outlier_px is {} (expected >= 0)", context, marker_outlier_px));
  }
  if (!(max_translation_sigma_m > 0.0)) {
    throw InputError(
        fmt::format("{}: board.max_translation_sigma_m is {} (expected > 0)", context, max_translation_sigma_m));
  }
  if (!(max_rotation_sigma_deg > 0.0)) {
    throw InputError(
        fmt::format("{}: board.max_rotation_sigma_deg is {} (expected > 0)", context, max_rotation_sigma_deg));
  }
  if (!(corner_sigma_floor_px >= 0.0)) {
    throw InputError(
        fmt::format("{}: board.corner_sigma_floor_px is {} (expected >= 0)", context, corner_sigma_floor_px));
  }
}

namespace {

struct Correspondence {
  Eigen::Vector3d p_B;
  Eigen::Vector2d uv;
};

/// Pixel residual of one corner under T_C_B = T0 * (exp(phi), rho); delta = [rho; phi].
/// At delta = 0 this perturbation agrees with T0 * Exp(delta) to first order.
struct CornerResidual {
  const FisheyeCamera* camera;
  Pose T0;
  Eigen::Vector3d p_B;
  Eigen::Vector2d uv;

  template <typename T>
  bool operator()(const T* delta, T* residual) const {
    const T p[3] = {T(p_B.x()), T(p_B.y()), T(p_B.z())};
    T p_C[3];
    transform(T0, delta, p, p_C);
    T projected[2];
    if (!project_fisheye(*camera, p_C, projected)) return false;
    residual[0] = projected[0] - T(uv.x());
    residual[1] = projected[1] - T(uv.y());
    return true;
  }
};

std::optional<Pose> initial_pose(const std::vector<Correspondence>& points, const FisheyeCamera& camera,
                                 const std::vector<int>& ids, const TargetModel& target) {
  const cv::Matx33d K(camera.fx_px, 0, camera.cx_px, 0, camera.fy_px, camera.cy_px, 0, 0, 1);
  const cv::Vec4d D(camera.distortion[0], camera.distortion[1], camera.distortion[2], camera.distortion[3]);
  std::vector<cv::Point2d> distorted, normalised;
  for (const Correspondence& c : points) distorted.emplace_back(c.uv.x(), c.uv.y());
  cv::fisheye::undistortPoints(distorted, normalised, K, D);
  cv::Vec3d rvec, tvec;
  bool ok = false;
  Pose T_M_B = Pose::Identity();
  if (ids.size() == 1) {
    // One marker: IPPE on its own square (ArUco's corner order), then into B.
    const MarkerPlacement* marker = target.find(ids[0]);
    std::vector<cv::Point3d> object;
    for (const Eigen::Vector3d& p : marker_corners_M(target.marker_size_m)) object.emplace_back(p.x(), p.y(), p.z());
    ok = cv::solvePnP(object, normalised, cv::Matx33d::eye(), cv::noArray(), rvec, tvec, false,
                      cv::SOLVEPNP_IPPE_SQUARE);
    T_M_B = marker->T_B_M.inverse();
  } else {
    std::vector<cv::Point3d> object;
    for (const Correspondence& c : points) object.emplace_back(c.p_B.x(), c.p_B.y(), c.p_B.z());
    ok = cv::solvePnP(object, normalised, cv::Matx33d::eye(), cv::noArray(), rvec, tvec, false, cv::SOLVEPNP_SQPNP);
  }
  if (!ok) return std::nullopt;
  cv::Matx33d R;
  cv::Rodrigues(rvec, R);
  Pose T = Pose::Identity();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) T.linear()(r, c) = R(r, c);
    T.translation()[r] = tvec[r];
  }
  T = T * T_M_B;
  if (!T.matrix().allFinite()) return std::nullopt;
  return T;
}

void add_residuals(ceres::Problem& problem, const std::vector<Correspondence>& points, const FisheyeCamera& camera,
                   const Pose& T0, double* delta) {
  for (const Correspondence& c : points) {
    auto* cost = new ceres::AutoDiffCostFunction<CornerResidual, 2, 6>(new CornerResidual{&camera, T0, c.p_B, c.uv});
    problem.AddResidualBlock(cost, nullptr, delta);
  }
}

}  // namespace

double corner_rms_px(const std::vector<MarkerObservation>& observations, const TargetModel& target,
                     const FisheyeCamera& camera, const Pose& T_C_B) {
  double sum = 0.0;
  int n = 0;
  for (const MarkerObservation& o : observations) {
    const MarkerPlacement* marker = target.find(o.id);
    if (!marker) continue;
    const auto corners = target.corners_B(*marker);
    for (int k = 0; k < 4; ++k) {
      const auto uv = camera.project_unbounded(T_C_B * corners[k]);
      if (!uv) continue;
      sum += (*uv - o.corners_px[k]).squaredNorm();
      ++n;
    }
  }
  return n > 0 ? std::sqrt(sum / n) : 0.0;
}

namespace {

BoardPoseResult fit_once(const std::vector<MarkerObservation>& observations, const TargetModel& target,
                         const FisheyeCamera& camera, const BoardPoseOptions& options) {
  BoardPoseResult result;
  std::vector<Correspondence> points;
  std::vector<int> ids;
  for (const MarkerObservation& o : observations) {
    const MarkerPlacement* marker = target.find(o.id);
    if (!marker || std::find(ids.begin(), ids.end(), o.id) != ids.end()) continue;
    ids.push_back(o.id);
    const auto corners = target.corners_B(*marker);
    for (int k = 0; k < 4; ++k) points.push_back({corners[k], o.corners_px[k]});
  }
  if (ids.empty()) {
    result.rejection = "no_markers";
    return result;
  }
  if (static_cast<int>(ids.size()) < options.min_markers) {
    result.rejection = "too_few_markers";
    return result;
  }
  const auto start = initial_pose(points, camera, ids, target);
  if (!start) {
    result.rejection = "pose_failed";
    return result;
  }
  Pose T = *start;
  // Two rounds: solve around the start, then re-centre so the Jacobian for the
  // covariance is taken at the solution with delta = 0.
  for (int round = 0; round < 2; ++round) {
    Vector6d delta = Vector6d::Zero();
    ceres::Problem problem;
    add_residuals(problem, points, camera, T, delta.data());
    ceres::Solver::Options solver;
    solver.linear_solver_type = ceres::DENSE_QR;
    solver.max_num_iterations = 50;
    solver.function_tolerance = 1e-12;
    solver.parameter_tolerance = 1e-12;
    solver.gradient_tolerance = 1e-14;
    solver.logging_type = ceres::SILENT;
    if (!solve_usable(solver, problem)) {
      result.rejection = "pose_failed";
      return result;
    }
    T = apply(T, delta);
  }
  for (const Correspondence& c : points) {
    if (!((T * c.p_B).z() > 0.0)) {
      result.rejection = "pose_failed";
      return result;
    }
  }
  Vector6d zero = Vector6d::Zero();
  ceres::Problem problem;
  add_residuals(problem, points, camera, T, zero.data());
  double cost = 0.0;
  std::vector<double> residuals;
  ceres::CRSMatrix crs;
  problem.Evaluate(ceres::Problem::EvaluateOptions(), &cost, &residuals, nullptr, &crs);
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(crs.num_rows, crs.num_cols);
  for (int r = 0; r < crs.num_rows; ++r) {
    for (int k = crs.rows[r]; k < crs.rows[r + 1]; ++k) J(r, crs.cols[k]) = crs.values[k];
  }
  const double n = static_cast<double>(residuals.size());
  double ssr = 0.0;
  for (double r : residuals) ssr += r * r;
  const double rms = std::sqrt(ssr / (0.5 * n));  // per corner: sqrt(mean of dx^2 + dy^2)
  const double dof = std::max(n - 6.0, 1.0);
  const double s2 = std::max(ssr / dof, options.corner_sigma_floor_px * options.corner_sigma_floor_px);
  const Matrix6d information = J.transpose() * J;
  BoardPose pose;
  pose.T_C_B = T;
  pose.covariance = s2 * information.ldlt().solve(Matrix6d::Identity());
  pose.rms_px = rms;
  pose.marker_ids = ids;
  result.pose = pose;
  return result;
}

/// RMS reprojection error of each target marker's corners under T_C_B (px).
std::map<int, double> marker_rms(const std::vector<MarkerObservation>& observations, const TargetModel& target,
                                 const FisheyeCamera& camera, const Pose& T_C_B) {
  std::map<int, double> out;
  for (const MarkerObservation& o : observations) {
    if (target.find(o.id) && !out.count(o.id)) out[o.id] = corner_rms_px({o}, target, camera, T_C_B);
  }
  return out;
}

}  // namespace

double largest_sigma(const Eigen::Matrix3d& covariance) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(covariance, Eigen::EigenvaluesOnly);
  return std::sqrt(std::max(eigen.eigenvalues().maxCoeff(), 0.0));
}

bool within_covariance_bound(const BoardPose& pose, const BoardPoseOptions& options) {
  const double translation = largest_sigma(pose.covariance.topLeftCorner<3, 3>());
  const double rotation = largest_sigma(pose.covariance.bottomRightCorner<3, 3>());
  return translation <= options.max_translation_sigma_m && rotation <= options.max_rotation_sigma_deg * M_PI / 180.0;
}

BoardPoseResult estimate_board_pose(const std::vector<MarkerObservation>& observations, const TargetModel& target,
                                    const FisheyeCamera& camera, const BoardPoseOptions& options) {
  std::vector<MarkerObservation> used = observations;
  std::vector<int> dropped;
  const auto without = [](const std::vector<MarkerObservation>& all, int id) {
    std::vector<MarkerObservation> out;
    for (const MarkerObservation& o : all) {
      if (o.id != id) out.push_back(o);
    }
    return out;
  };
  // The fit's RMS is judged once the outliers are out.
  const auto judged = [&](BoardPoseResult result) {
    if (result.pose && result.pose->rms_px > options.max_rms_px) {
      result.pose.reset();
      result.rejection = "reprojection_error";
    }
    if (result.pose && !within_covariance_bound(*result.pose, options)) {
      result.pose.reset();
      result.rejection = "covariance_bound";
    }
    return result;
  };
  for (;;) {
    BoardPoseResult result = fit_once(used, target, camera, options);
    if (!result.pose) return result;
    result.pose->dropped_ids = dropped;
    if (static_cast<int>(result.pose->marker_ids.size()) <= options.min_markers) return judged(result);
    int grazing = -1;
    double steepest = options.max_marker_incidence_deg * M_PI / 180.0;
    for (const int id : result.pose->marker_ids) {
      const Pose T_C_M = result.pose->T_C_B * target.find(id)->T_B_M;
      const double incidence =
          std::acos(std::clamp(-T_C_M.linear().col(2).dot(T_C_M.translation().normalized()), -1.0, 1.0));
      if (incidence > steepest) grazing = id, steepest = incidence;
    }
    if (grazing >= 0) {
      dropped.push_back(grazing);
      used = without(used, grazing);
      continue;
    }
    if (options.marker_outlier_px <= 0.0) return judged(result);
    const std::map<int, double> rms = marker_rms(used, target, camera, result.pose->T_C_B);
    double worst = 0.0;
    for (const auto& [id, r] : rms) worst = std::max(worst, r);
    if (worst <= options.marker_outlier_px) return judged(result);
    // A bad marker pulls the joint fit towards itself and spreads its error over the
    // others, so judge each marker by the fit of the others: an outlier is predicted
    // badly by a fit that is itself good.
    int outlier = -1;
    double best_ratio = 4.0;
    for (const auto& [id, r] : rms) {
      const std::vector<MarkerObservation> rest = without(used, id);
      const BoardPoseResult fit = fit_once(rest, target, camera, options);
      if (!fit.pose) continue;
      double left_out = 0.0;
      for (const MarkerObservation& o : used) {
        if (o.id == id) left_out = corner_rms_px({o}, target, camera, fit.pose->T_C_B);
      }
      const double ratio = left_out / std::max(fit.pose->rms_px, 1e-6);
      if (left_out > options.marker_outlier_px && ratio > best_ratio) outlier = id, best_ratio = ratio;
    }
    if (outlier < 0) return judged(result);
    dropped.push_back(outlier);
    used = without(used, outlier);
  }
}

}  // namespace camstick::vision
