#include "core/vision/target_refinement.h"

#include <ceres/ceres.h>
#include <ceres/rotation.h>
#include <fmt/format.h>

#include <cmath>

#include "core/camera/fisheye_projection.h"
#include "core/errors.h"
#include "core/vision/least_squares.h"
#include "core/vision/pose_perturbation.h"

namespace camstick::vision {

void TargetRefinementOptions::validate(const std::string& context) const {
  if (max_images < 1)
    throw InputError(fmt::format("{}: refinement.max_images is {} (expected >= 1)", context, max_images));
  if (min_images < 1)
    throw InputError(fmt::format("{}: refinement.min_images is {} (expected >= 1)", context, min_images));
}

namespace {

struct MarkerCornerResidual {
  const FisheyeCamera* camera;
  Pose T_C_B0, T_B_M0;
  Eigen::Vector3d p_M;
  Eigen::Vector2d uv;

  template <typename T>
  bool operator()(const T* delta_C_B, const T* delta_B_M, T* residual) const {
    const T p[3] = {T(p_M.x()), T(p_M.y()), T(p_M.z())};
    T p_B[3], p_C[3], projected[2];
    transform(T_B_M0, delta_B_M, p, p_B);
    transform(T_C_B0, delta_C_B, p_B, p_C);
    if (!project_fisheye(*camera, p_C, projected)) return false;
    residual[0] = projected[0] - T(uv.x());
    residual[1] = projected[1] - T(uv.y());
    return true;
  }
};

struct Blocks {
  std::vector<Vector6d> images;
  std::map<int, Vector6d> markers;
};

/// Adds every corner residual; returns the number of residuals (2 per corner).
int build(ceres::Problem& problem, Blocks& blocks, const std::vector<const RefinementImage*>& used,
          const std::vector<Pose>& T_C_B, const std::map<int, Pose>& T_B_M, const TargetModel& target,
          const FisheyeCamera& camera, int reference) {
  int residuals = 0;
  for (size_t i = 0; i < used.size(); ++i) {
    for (const MarkerObservation& o : used[i]->markers) {
      if (!T_B_M.count(o.id)) continue;
      const auto corners = marker_corners_M(target.marker_size_m);
      for (int k = 0; k < 4; ++k) {
        auto* cost = new ceres::AutoDiffCostFunction<MarkerCornerResidual, 2, 6, 6>(
            new MarkerCornerResidual{&camera, T_C_B[i], T_B_M.at(o.id), corners[k], o.corners_px[k]});
        problem.AddResidualBlock(cost, nullptr, blocks.images[i].data(), blocks.markers[o.id].data());
        residuals += 2;
      }
    }
  }
  if (problem.HasParameterBlock(blocks.markers[reference].data())) {
    problem.SetParameterBlockConstant(blocks.markers[reference].data());
  }
  return residuals;
}

double rms(const std::vector<const RefinementImage*>& used, const std::vector<Pose>& T_C_B,
           const std::map<int, Pose>& T_B_M, const TargetModel& target, const FisheyeCamera& camera) {
  double sum = 0.0;
  long n = 0;
  for (size_t i = 0; i < used.size(); ++i) {
    for (const MarkerObservation& o : used[i]->markers) {
      if (!T_B_M.count(o.id)) continue;
      const auto corners = marker_corners_M(target.marker_size_m);
      for (int k = 0; k < 4; ++k) {
        const auto uv = camera.project_unbounded(T_C_B[i] * T_B_M.at(o.id) * corners[k]);
        if (!uv) continue;
        sum += (*uv - o.corners_px[k]).squaredNorm();
        ++n;
      }
    }
  }
  return n > 0 ? std::sqrt(sum / n) : 0.0;
}

}  // namespace

TargetRefinement refine_target(const std::vector<RefinementImage>& images, const TargetModel& target,
                               const FisheyeCamera& camera, const TargetRefinementOptions& options) {
  options.validate("target refinement");
  target.validate("target refinement");
  const int reference = options.reference_marker >= 0 ? options.reference_marker : target.markers.front().id;
  if (!target.find(reference)) {
    throw InputError(
        fmt::format("target refinement: refinement.reference_marker {} is not a marker of the target", reference));
  }
  std::vector<const RefinementImage*> usable;
  for (const RefinementImage& image : images) {
    int known = 0;
    for (const MarkerObservation& o : image.markers) known += target.find(o.id) ? 1 : 0;
    if (known >= 2) usable.push_back(&image);
  }
  if (static_cast<int>(usable.size()) < options.min_images) {
    throw DegenerateInputError(
        fmt::format("target refinement: {} of {} images show two or more target markers "
                    "(expected at least {} to relate the markers)",
                    usable.size(), images.size(), options.min_images));
  }
  std::vector<const RefinementImage*> used;
  const size_t count = std::min(usable.size(), static_cast<size_t>(options.max_images));
  for (size_t i = 0; i < count; ++i) used.push_back(usable[i * usable.size() / count]);

  std::vector<Pose> T_C_B;
  for (const RefinementImage* image : used) T_C_B.push_back(image->T_C_B);
  std::map<int, Pose> T_B_M;
  for (const MarkerPlacement& m : target.markers) T_B_M[m.id] = m.T_B_M;
  TargetRefinement out;
  out.images_used = static_cast<int>(used.size());
  out.rms_px_before = rms(used, T_C_B, T_B_M, target, camera);

  // Solve around the start, re-centre, and take the covariance at the solution.
  int residual_count = 0;
  for (int round = 0; round < 2; ++round) {
    Blocks blocks;
    blocks.images.assign(used.size(), Vector6d::Zero());
    for (const auto& [id, pose] : T_B_M) blocks.markers[id] = Vector6d::Zero();
    ceres::Problem problem;
    residual_count = build(problem, blocks, used, T_C_B, T_B_M, target, camera, reference);
    ceres::Solver::Options solver;
    solver.linear_solver_type = ceres::SPARSE_SCHUR;
    solver.max_num_iterations = 100;
    solver.function_tolerance = 1e-12;
    solver.parameter_tolerance = 1e-12;
    solver.logging_type = ceres::SILENT;
    ceres::Solver::Summary summary;
    if (!solve_usable(solver, problem, &summary)) {
      throw DegenerateInputError("target refinement: the least-squares problem did not converge (" + summary.message +
                                 ")");
    }
    for (size_t i = 0; i < used.size(); ++i) T_C_B[i] = apply(T_C_B[i], blocks.images[i]);
    for (auto& [id, pose] : T_B_M) pose = apply(pose, blocks.markers[id]);
  }
  out.rms_px_after = rms(used, T_C_B, T_B_M, target, camera);

  Blocks blocks;
  blocks.images.assign(used.size(), Vector6d::Zero());
  for (const auto& [id, pose] : T_B_M) blocks.markers[id] = Vector6d::Zero();
  ceres::Problem problem;
  build(problem, blocks, used, T_C_B, T_B_M, target, camera, reference);
  const int parameters = 6 * (static_cast<int>(used.size()) + static_cast<int>(T_B_M.size()) - 1);
  const double s2 =
      out.rms_px_after * out.rms_px_after * 0.5 * residual_count / std::max(1, residual_count - parameters);
  ceres::Covariance::Options covariance_options;
  ceres::Covariance covariance(covariance_options);
  std::vector<std::pair<const double*, const double*>> pairs;
  for (const auto& [id, delta] : blocks.markers) {
    if (id != reference && problem.HasParameterBlock(delta.data())) pairs.emplace_back(delta.data(), delta.data());
  }
  const bool have_covariance = covariance.Compute(pairs, &problem);
  out.target = target;
  for (MarkerPlacement& m : out.target.markers) {
    m.T_B_M = T_B_M.at(m.id);
    Matrix6d C = Matrix6d::Zero();
    if (have_covariance && m.id != reference && problem.HasParameterBlock(blocks.markers[m.id].data())) {
      Eigen::Matrix<double, 6, 6, Eigen::RowMajor> block;
      covariance.GetCovarianceBlock(blocks.markers[m.id].data(), blocks.markers[m.id].data(), block.data());
      C = s2 * block;
    }
    out.covariance[m.id] = C;
  }
  return out;
}

}  // namespace camstick::vision
