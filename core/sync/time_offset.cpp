#include "core/sync/time_offset.h"

#include <fmt/format.h>

#include <Eigen/SVD>
#include <cmath>
#include <vector>

#include "core/errors.h"
#include "core/fusion/rts_smoother.h"
#include "core/geometry/so3.h"
#include "core/stream/trajectory_lookup.h"

namespace camstick::sync {
namespace {

/// Rotation closest to M (Frobenius), the chordal mean of the rotations summed into M.
Eigen::Matrix3d project(const Eigen::Matrix3d& M) { return so3::project_to_rotation(M); }

/// R minimising sum |a_i - R b_i|^2 (Kabsch).
Eigen::Matrix3d align_vectors(const std::vector<Eigen::Vector3d>& a, const std::vector<Eigen::Vector3d>& b) {
  Eigen::Matrix3d H = Eigen::Matrix3d::Zero();
  for (size_t i = 0; i < a.size(); ++i) H += a[i] * b[i].transpose();
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(H, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
  D(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0 ? -1.0 : 1.0;
  return svd.matrixU() * D * svd.matrixV().transpose();
}

class Alignment {
 public:
  Alignment(const Trajectory& tracking, const Trajectory& T_C_B, const TimeOffsetOptions& options)
      : tracking_(tracking), T_C_B_(T_C_B), options_(options) {
    // Interpolation across at most 2.5 tracking intervals (one missing sample).
    const double span = tracking.back().t_s - tracking.front().t_s;
    max_gap_s_ = 2.5 * span / std::max<size_t>(1, tracking.size() - 1);
  }

  struct Result {
    double cost = 0.0;
    long n = 0;
    Eigen::Matrix3d X = Eigen::Matrix3d::Identity(), Z = Eigen::Matrix3d::Identity();
  };

  /// Best rotations and residual cost for image stamps shifted back by `offset_s`.
  Result evaluate(double offset_s) const {
    std::vector<Eigen::Matrix3d> A, B;  // R_W_H at exposure, R_C_B
    std::vector<double> t;
    for (const StampedPose& image : T_C_B_) {
      const Lookup r = pose_at(tracking_, image.t_s - offset_s, max_gap_s_);
      if (!r.ok()) continue;
      A.push_back(r.T.linear());
      B.push_back(image.pose.linear());
      t.push_back(image.t_s);
    }
    Result res;
    res.n = static_cast<long>(A.size());
    if (res.n < 20) return res;
    // R_H_C from relative rotations: log(A_i^T A_j) = X log(B_i B_j^T).
    std::vector<Eigen::Vector3d> a, b;
    for (size_t i = 0, j = 0; i < A.size(); ++i) {
      while (j < A.size() && t[j] < t[i] + options_.pair_spacing_s) ++j;
      if (j >= A.size()) break;
      a.push_back(so3::log(A[i].transpose() * A[j]));
      b.push_back(so3::log(B[i] * B[j].transpose()));
    }
    if (a.size() < 3) return res;
    res.X = align_vectors(a, b);
    // A_i X = Z B_i^T: alternate the two chordal means.
    for (int iteration = 0; iteration < 4; ++iteration) {
      Eigen::Matrix3d M = Eigen::Matrix3d::Zero();
      for (size_t i = 0; i < A.size(); ++i) M += A[i] * res.X * B[i];
      res.Z = project(M);
      M.setZero();
      for (size_t i = 0; i < A.size(); ++i) M += A[i].transpose() * res.Z * B[i].transpose();
      res.X = project(M);
    }
    for (size_t i = 0; i < A.size(); ++i) res.cost += so3::log(B[i] * res.Z.transpose() * A[i] * res.X).squaredNorm();
    return res;
  }

 private:
  const Trajectory& tracking_;
  const Trajectory& T_C_B_;
  const TimeOffsetOptions& options_;
  double max_gap_s_ = 0.0;
};

}  // namespace

void TimeOffsetOptions::validate() const {
  const auto require = [](bool ok, const char* field, double value, const char* rule) {
    if (!ok) throw InputError(fmt::format("time offset option '{}' is {} (expected {})", field, value, rule));
  };
  require(std::isfinite(max_offset_s) && max_offset_s > 0.0, "max_offset_s", max_offset_s, "> 0");
  require(std::isfinite(grid_step_s) && grid_step_s > 0.0 && grid_step_s <= max_offset_s, "grid_step_s", grid_step_s,
          "in (0, max_offset_s]");
  require(std::isfinite(pair_spacing_s) && pair_spacing_s > 0.0, "pair_spacing_s", pair_spacing_s, "> 0");
  smoothing.validate();
}

TimeOffsetEstimate estimate_time_offset(const Trajectory& T_W_H, const Trajectory& T_C_B,
                                        const TimeOffsetOptions& options) {
  options.validate();
  if (T_W_H.size() < 2) throw DegenerateInputError("time offset: fewer than 2 tracking samples");
  Trajectory tracking = T_W_H;
  if (options.smooth_tracking) {
    // The controller as its own "camera" (identity hand-eye), smoothed at its own stamps.
    std::vector<PoseSample> stream;
    std::vector<double> stamps;
    for (const StampedPose& s : T_W_H) {
      stream.push_back({s.t_s, 1, s.pose, std::nullopt, true});
      stamps.push_back(s.t_s);
    }
    fusion::FusionOptions smoothing = options.smoothing;
    smoothing.single_device = true;  // one controller: nothing else can confirm its start
    const fusion::FusionRun run = fusion::smooth(stream, stamps, Pose::Identity(), Pose::Identity(), smoothing);
    tracking.clear();
    for (const fusion::CameraEstimate& e : run.estimates) {
      if (e.valid) tracking.push_back({e.t_s, e.T_W_C});
    }
  }
  const Alignment alignment(tracking, T_C_B, options);

  // Coarse grid, then golden section around the best grid point.
  const long steps = static_cast<long>(std::floor(options.max_offset_s / options.grid_step_s));
  double best = 0.0, best_cost = std::numeric_limits<double>::infinity();
  long best_n = 0;
  for (long k = -steps; k <= steps; ++k) {
    const double offset = k * options.grid_step_s;
    const Alignment::Result r = alignment.evaluate(offset);
    if (r.n < 20) continue;
    // Compare mean costs: the number of overlapping images may change at the range's ends.
    if (r.cost / r.n < best_cost) {
      best_cost = r.cost / r.n;
      best = offset;
      best_n = r.n;
    }
  }
  if (best_n < 20) {
    throw DegenerateInputError(fmt::format("time offset: only {} images overlap the tracking (need 20)", best_n));
  }
  const auto mean_cost = [&](double offset) {
    const Alignment::Result r = alignment.evaluate(offset);
    return r.n >= 20 ? r.cost / r.n : std::numeric_limits<double>::infinity();
  };
  const double golden = 0.5 * (std::sqrt(5.0) - 1.0);
  double lo = best - options.grid_step_s, hi = best + options.grid_step_s;
  double x1 = hi - golden * (hi - lo), x2 = lo + golden * (hi - lo);
  double f1 = mean_cost(x1), f2 = mean_cost(x2);
  while (hi - lo > 1e-7) {
    if (f1 < f2) {
      hi = x2, x2 = x1, f2 = f1;
      x1 = hi - golden * (hi - lo), f1 = mean_cost(x1);
    } else {
      lo = x1, x1 = x2, f1 = f2;
      x2 = lo + golden * (hi - lo), f2 = mean_cost(x2);
    }
  }
  TimeOffsetEstimate out;
  out.offset_s = 0.5 * (lo + hi);
  const Alignment::Result at = alignment.evaluate(out.offset_s);
  out.images_used = at.n;
  out.R_H_C = at.X;
  out.R_W_B = at.Z;
  // Least squares in one parameter: var = 2 sigma^2 / J'' with sigma^2 the residual
  // variance per component (3 per image, 6 rotation parameters and the offset fitted).
  const double dof = 3.0 * at.n - 7.0;
  const double sigma2 = at.cost / dof;
  out.residual_rms_rad = std::sqrt(sigma2);
  const double h = 2e-3;
  const double n = static_cast<double>(at.n);
  const double curvature =
      n * (mean_cost(out.offset_s + h) - 2.0 * at.cost / n + mean_cost(out.offset_s - h)) / (h * h);
  out.std_s = curvature > 0.0 ? std::sqrt(2.0 * sigma2 / curvature) : std::numeric_limits<double>::infinity();
  return out;
}

}  // namespace camstick::sync
