#include "core/handeye/recording_refinement.h"

#include <fmt/format.h>

#include <Eigen/Cholesky>
#include <algorithm>
#include <array>
#include <cmath>
#include <memory>

#include "core/errors.h"
#include "core/fusion/chi_square.h"
#include "core/geometry/pose_ops.h"
#include "core/handeye/ceres_pose.h"
#include "core/handeye/gyro_interval.h"
#include "core/handeye/marginal_covariance.h"
#include "core/handeye/recording_residuals.h"
#include "core/stream/trajectory_lookup.h"
#include "core/system/interrupt.h"
#include "core/units.h"

namespace camstick::handeye {

namespace refine_reason {
std::string controller(int k, const char* what) { return fmt::format("controller_{}_{}", k, what); }
std::string imu(int device, const char* what) { return fmt::format("imu_{}_{}", device, what); }
}  // namespace refine_reason

namespace {

namespace r = residuals;

/// Images and observations at the same stamp (written with 9 decimals) are one exposure.
constexpr double kStampTolerance_s = 1e-6;

void check_positive(const char* field, double value) {
  if (!(value > 0.0) || !std::isfinite(value)) {
    throw InputError(fmt::format("refine.{} = {} (expected a finite value > 0)", field, value));
  }
}

void check_non_negative(const char* field, double value) {
  if (!(value >= 0.0) || !std::isfinite(value)) {
    throw InputError(fmt::format("refine.{} = {} (expected a finite value >= 0)", field, value));
  }
}

/// One image (or observation) stamp with its camera pose block.
struct Exposure {
  double t_stamp = 0.0;
  int observation = -1;                        ///< index into target_in_camera, -1 without one
  bool measured[2] = {false, false};           ///< controller k has a pose at the stamp
  r::PoseOf<double> T_W_H[2];                  ///< the controllers interpolated to the stamp
  double interpolation_scale[2] = {1.0, 1.0};  ///< (1 - a)^2 + a^2 for a white error
  PoseBlock camera{Pose::Identity()};
};

/// The state of the problem, kept across the two solves.
struct Problem {
  const RecordingObservations& in;
  const RefinementPrior& prior;
  const RecordingRefinementOptions& o;
  std::vector<Exposure> exposures;
  std::vector<bool> target_active;         ///< per exposure (with an observation)
  std::vector<bool> controller_active[2];  ///< per exposure
  PoseBlock X[2] = {PoseBlock(Pose::Identity()), PoseBlock(Pose::Identity())};
  PoseBlock W_B{Pose::Identity()};
  double d = 0.0;
  /// Gyro bias blocks per device and segment (map nodes: stable addresses), kept across solves.
  std::map<int, std::map<long, std::array<double, 3>>> biases;
  std::map<std::string, long> rejected;
  std::map<int, long> imu_used;
  long gyro_intervals = 0;
  long target_without_motion = 0;  ///< target residuals of the last build without a velocity

  Problem(const RecordingObservations& observations, const RefinementPrior& p, const RecordingRefinementOptions& opt)
      : in(observations), prior(p), o(opt) {}

  Matrix6d target_covariance(int observation) const {
    if (in.target_covariances) return (*in.target_covariances)[static_cast<size_t>(observation)];
    return per_axis_covariance(o.vision_translation_sigma_m, o.vision_rotation_sigma_deg * units::kRadPerDeg);
  }

  /// Per-axis 1 / sigma of the tracker's stationary error.
  Vector6d tracker_whitening() const {
    const double s_t = o.tracker.translation_sigma_m * std::sqrt(o.tracker.variance_scale);
    const double s_r = o.tracker.rotation_sigma_rad * std::sqrt(o.tracker.variance_scale);
    Vector6d w;
    w << Eigen::Vector3d::Constant(1.0 / s_t), Eigen::Vector3d::Constant(1.0 / s_r);
    return w;
  }
};

/// Builds the exposures, their initial camera poses and T_W_B (counting what is left out).
void make_exposures(Problem& p) {
  const Trajectory& observations = *p.in.target_in_camera;
  std::vector<double> stamps = p.in.image_stamps_s;
  long images_without_target = 0;
  // Merge the image stamps with the observations' (each observation at its own image).
  std::vector<Exposure> merged;
  size_t next_obs = 0;
  auto take_observation = [&](double t) -> int {
    while (next_obs < observations.size() && observations[next_obs].t_s < t - kStampTolerance_s) {
      // an observation between two images (or without images.csv): an exposure of its own
      Exposure e;
      e.t_stamp = observations[next_obs].t_s;
      e.observation = static_cast<int>(next_obs);
      merged.push_back(e);
      ++next_obs;
    }
    if (next_obs < observations.size() && std::abs(observations[next_obs].t_s - t) <= kStampTolerance_s) {
      return static_cast<int>(next_obs++);
    }
    return -1;
  };
  for (const double t : stamps) {
    const int obs = take_observation(t);
    Exposure e;
    e.t_stamp = t;
    e.observation = obs;
    if (obs < 0) ++images_without_target;
    merged.push_back(e);
  }
  take_observation(std::numeric_limits<double>::infinity());
  if (images_without_target > 0) p.rejected[refine_reason::kTargetNotDetected] = images_without_target;

  const Trajectory* tracks[2] = {p.in.controller_1, p.in.controller_2};
  const Pose X_prior[2] = {p.prior.T_H1_C, p.prior.T_H2_C};
  for (Exposure& e : merged) {
    if (e.observation >= 0 && !observations[static_cast<size_t>(e.observation)].pose.matrix().allFinite()) {
      ++p.rejected[refine_reason::kTargetNonFinite];
      e.observation = -1;
    }
    Lookup lookup[2];
    std::vector<Pose> camera_seen;
    for (int k = 0; k < 2; ++k) {
      lookup[k] = pose_at(*tracks[k], e.t_stamp, p.o.max_tracking_gap_s);
      e.measured[k] = lookup[k].ok();
      if (!e.measured[k]) continue;
      e.T_W_H[k] = r::pose_of(lookup[k].T);
      const double a = lookup[k].alpha;
      e.interpolation_scale[k] = p.o.tracker.correlation_time_s > 0.0 ? 1.0 : (1.0 - a) * (1.0 - a) + a * a;
      camera_seen.push_back(lookup[k].T * X_prior[k]);
    }
    if (camera_seen.empty()) {
      ++p.rejected[e.observation >= 0 ? refine_reason::kTargetNoTracking : refine_reason::kImageNoTracking];
      continue;
    }
    for (int k = 0; k < 2; ++k) {
      if (lookup[k].status == LookupStatus::kMissing) ++p.rejected[refine_reason::controller(k + 1, "no_tracking")];
      if (lookup[k].status == LookupStatus::kGap) ++p.rejected[refine_reason::controller(k + 1, "tracking_gap")];
      if (lookup[k].status == LookupStatus::kNonFinite) ++p.rejected[refine_reason::controller(k + 1, "non_finite")];
    }
    e.camera = PoseBlock(mean(camera_seen));
    p.exposures.push_back(e);
  }
  std::vector<Pose> W_B_seen;
  for (const Exposure& e : p.exposures) {
    if (e.observation >= 0) W_B_seen.push_back(e.camera.pose() * observations[static_cast<size_t>(e.observation)].pose);
  }
  if (W_B_seen.empty()) {
    throw InputError(fmt::format(
        "refine: none of the {} target observations has a controller pose at its stamp (expected the target seen "
        "while a controller is tracked; rejected: {} without tracking)",
        observations.size(), p.rejected[refine_reason::kTargetNoTracking]));
  }
  p.W_B = PoseBlock(mean(W_B_seen));
  p.target_active.assign(p.exposures.size(), false);
  for (size_t i = 0; i < p.exposures.size(); ++i) p.target_active[i] = p.exposures[i].observation >= 0;
  for (int k = 0; k < 2; ++k) {
    p.controller_active[k].resize(p.exposures.size());
    for (size_t i = 0; i < p.exposures.size(); ++i) p.controller_active[k][i] = p.exposures[i].measured[k];
  }
}

Matrix6d whitening_of(const Matrix6d& covariance, const std::string& what) {
  const Eigen::LLT<Matrix6d> llt(0.5 * (covariance + covariance.transpose()));
  if (llt.info() != Eigen::Success || !covariance.allFinite()) {
    throw InputError(
        fmt::format("refine: the covariance of {} is not positive definite (expected a prior with a "
                    "positive variance on every axis)",
                    what));
  }
  return llt.matrixL().solve(Matrix6d::Identity());
}

/// The poses a < b the camera's velocity at pose i comes from (i one of them or between):
/// the neighbours within max_motion_interval_s; none (a = b = -1) when neither is.
struct MotionSpan {
  long a = -1, b = -1;
};
MotionSpan motion_around(const Problem& p, size_t i) {
  const auto& x = p.exposures;
  const double limit = p.o.max_motion_interval_s;
  const bool before = i > 0 && x[i].t_stamp - x[i - 1].t_stamp <= limit;
  const bool after = i + 1 < x.size() && x[i + 1].t_stamp - x[i].t_stamp <= limit;
  const long n = static_cast<long>(i);
  if (before && after) return {n - 1, n + 1};
  if (before) return {n - 1, n};
  if (after) return {n, n + 1};
  return {};
}

/// The target residual of pose i (`whitening` applied), at the current values.
Vector6d target_residual(Problem& p, size_t i, const Matrix6d& whitening) {
  const Exposure& e = p.exposures[i];
  const r::TargetObservation t{r::pose_of((*p.in.target_in_camera)[static_cast<size_t>(e.observation)].pose), whitening,
                               0.0};
  const MotionSpan m = motion_around(p, i);
  Vector6d residual;
  if (m.a < 0) {
    r::TargetObservationStill{t}(e.camera.values, p.W_B.values, residual.data());
    return residual;
  }
  const Exposure& a = p.exposures[static_cast<size_t>(m.a)];
  const Exposure& b = p.exposures[static_cast<size_t>(m.b)];
  r::TargetObservation spanned = t;
  spanned.span_s = b.t_stamp - a.t_stamp;
  if (m.a < static_cast<long>(i) && static_cast<long>(i) < m.b) {
    spanned(a.camera.values, e.camera.values, b.camera.values, p.W_B.values, &p.d, residual.data());
  } else {
    r::TargetObservationAtEnd{spanned, m.a == static_cast<long>(i)}(a.camera.values, b.camera.values, p.W_B.values,
                                                                    &p.d, residual.data());
  }
  return residual;
}

void add_target(Problem& p, ceres::Problem& problem, ceres::LossFunction* loss, size_t i) {
  Exposure& e = p.exposures[i];
  const int obs = e.observation;
  const r::TargetObservation t{r::pose_of((*p.in.target_in_camera)[static_cast<size_t>(obs)].pose),
                               whitening_of(p.target_covariance(obs), "a target observation"), 0.0};
  const MotionSpan m = motion_around(p, i);
  if (m.a < 0) {
    problem.AddResidualBlock(
        new ceres::AutoDiffCostFunction<r::TargetObservationStill, 6, 7, 7>(new r::TargetObservationStill{t}), loss,
        e.camera.values, p.W_B.values);
    ++p.target_without_motion;
    return;
  }
  Exposure& a = p.exposures[static_cast<size_t>(m.a)];
  Exposure& b = p.exposures[static_cast<size_t>(m.b)];
  r::TargetObservation spanned = t;
  spanned.span_s = b.t_stamp - a.t_stamp;
  if (m.a < static_cast<long>(i) && static_cast<long>(i) < m.b) {
    problem.AddResidualBlock(
        new ceres::AutoDiffCostFunction<r::TargetObservation, 6, 7, 7, 7, 7, 1>(new r::TargetObservation(spanned)),
        loss, a.camera.values, e.camera.values, b.camera.values, p.W_B.values, &p.d);
  } else {
    problem.AddResidualBlock(new ceres::AutoDiffCostFunction<r::TargetObservationAtEnd, 6, 7, 7, 7, 1>(
                                 new r::TargetObservationAtEnd{spanned, m.a == static_cast<long>(i)}),
                             loss, a.camera.values, b.camera.values, p.W_B.values, &p.d);
  }
}

class StopOnInterrupt : public ceres::IterationCallback {
 public:
  ceres::CallbackReturnType operator()(const ceres::IterationSummary&) override {
    return system::stop_requested() ? ceres::SOLVER_ABORT : ceres::SOLVER_CONTINUE;
  }
};

/// Adds the gyro residuals of `device` between consecutive exposures.
void add_gyro(Problem& p, ceres::Problem& problem, int device, const std::vector<ImuSample>& samples) {
  const double whitening_density = 1.0 / p.o.gyro.noise_density_rad_s_sqrt_hz;
  std::map<long, double*> segments;
  size_t used_until = 0;
  long used = 0;
  const double t0 = p.exposures.front().t_stamp;
  for (size_t i = 1; i < p.exposures.size(); ++i) {
    const double t_a = p.exposures[i - 1].t_stamp, t_b = p.exposures[i].t_stamp;
    if (t_b - t_a > p.o.max_imu_interval_s) continue;
    const auto interval = integrate_gyro(samples, t_a, t_b, p.o.max_tracking_gap_s);
    if (!interval) continue;
    const long segment = static_cast<long>(std::floor((t_a - t0) / p.o.gyro_bias_segment_s));
    auto& by_segment = p.biases[device];
    if (!by_segment.count(segment)) by_segment[segment] = {0.0, 0.0, 0.0};
    double* bias = by_segment[segment].data();
    segments[segment] = bias;
    r::GyroIntervalController body{interval->delta, interval->J_bias,
                                   whitening_density / std::sqrt(interval->duration_s)};
    double* camera_a = p.exposures[i - 1].camera.values;
    double* camera_b = p.exposures[i].camera.values;
    if (device == 0) {
      problem.AddResidualBlock(
          new ceres::AutoDiffCostFunction<r::GyroIntervalCamera, 3, 7, 7, 3>(new r::GyroIntervalCamera{body}), nullptr,
          camera_a, camera_b, bias);
    } else {
      problem.AddResidualBlock(new ceres::AutoDiffCostFunction<r::GyroIntervalController, 3, 7, 7, 7, 3>(
                                   new r::GyroIntervalController(body)),
                               nullptr, camera_a, camera_b, p.X[device - 1].values, bias);
    }
    ++p.gyro_intervals;
    const size_t last = interval->first_sample + static_cast<size_t>(interval->samples);
    const size_t from = std::max(used_until, interval->first_sample);
    if (last > from) used += static_cast<long>(last - from);
    used_until = std::max(used_until, last);
  }
  p.imu_used[device] = used;
  // The bias: a prior on the first segment, the random walk between the others.
  const double walk = p.o.gyro.bias_walk_rad_s2_sqrt_hz;
  long previous = 0;
  double* previous_block = nullptr;
  for (const auto& [segment, block] : segments) {
    if (!previous_block) {
      problem.AddResidualBlock(new ceres::AutoDiffCostFunction<r::BiasPrior, 3, 3>(
                                   new r::BiasPrior{1.0 / p.o.gyro.initial_bias_sigma_rad_s}),
                               nullptr, block);
    } else {
      const double span_s = static_cast<double>(segment - previous) * p.o.gyro_bias_segment_s;
      problem.AddResidualBlock(
          new ceres::AutoDiffCostFunction<r::BiasWalk, 3, 3, 3>(new r::BiasWalk{1.0 / (walk * std::sqrt(span_s))}),
          nullptr, previous_block, block);
    }
    previous = segment;
    previous_block = block;
  }
}

struct Built {
  std::unique_ptr<ceres::Problem> problem;
  std::unique_ptr<ceres::LossFunction> loss;
};

/// The least-squares problem over the active observations, from the current values.
Built build(Problem& p, bool robust) {
  Built b;
  if (robust && p.o.robust_loss == "huber") b.loss = std::make_unique<ceres::HuberLoss>(p.o.robust_scale);
  if (robust && p.o.robust_loss == "cauchy") b.loss = std::make_unique<ceres::CauchyLoss>(p.o.robust_scale);
  ceres::Problem::Options problem_options;
  problem_options.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  problem_options.manifold_ownership = ceres::TAKE_OWNERSHIP;
  b.problem = std::make_unique<ceres::Problem>(problem_options);
  ceres::Problem& problem = *b.problem;
  ceres::LossFunction* loss = b.loss.get();

  for (Exposure& e : p.exposures) problem.AddParameterBlock(e.camera.values, 7, new PoseManifold);
  for (PoseBlock* block : {&p.X[0], &p.X[1], &p.W_B}) problem.AddParameterBlock(block->values, 7, new PoseManifold);
  problem.AddParameterBlock(&p.d, 1);
  if (p.o.estimate_time_offset) {
    problem.SetParameterLowerBound(&p.d, 0, p.prior.time_offset_s - p.o.max_time_offset_change_s);
    problem.SetParameterUpperBound(&p.d, 0, p.prior.time_offset_s + p.o.max_time_offset_change_s);
  } else {
    problem.SetParameterBlockConstant(&p.d);
  }

  p.target_without_motion = 0;
  for (size_t i = 0; i < p.exposures.size(); ++i) {
    if (!p.target_active[i]) continue;
    add_target(p, problem, loss, i);
  }

  const Vector6d w_stationary = p.tracker_whitening();
  const double tau = p.o.tracker.correlation_time_s;
  for (int k = 0; k < 2; ++k) {
    long previous = -1;
    for (size_t i = 0; i < p.exposures.size(); ++i) {
      if (!p.controller_active[k][i]) continue;
      Exposure& e = p.exposures[i];
      if (previous < 0 || tau <= 0.0) {
        const Vector6d w = w_stationary / std::sqrt(e.interpolation_scale[k]);
        problem.AddResidualBlock(
            new ceres::AutoDiffCostFunction<r::ControllerFirst, 6, 7, 7>(new r::ControllerFirst{e.T_W_H[k], w}), loss,
            e.camera.values, p.X[k].values);
      } else {
        Exposure& a = p.exposures[static_cast<size_t>(previous)];
        const double phi = std::exp(-(e.t_stamp - a.t_stamp) / tau);
        const Vector6d w = w_stationary / std::sqrt(1.0 - phi * phi);
        problem.AddResidualBlock(new ceres::AutoDiffCostFunction<r::ControllerInnovation, 6, 7, 7, 7>(
                                     new r::ControllerInnovation{a.T_W_H[k], e.T_W_H[k], phi, w}),
                                 loss, a.camera.values, e.camera.values, p.X[k].values);
      }
      previous = static_cast<long>(i);
    }
  }

  const Pose X_prior[2] = {p.prior.T_H1_C, p.prior.T_H2_C};
  const Matrix6d covariance_prior[2] = {p.prior.covariance_H1_C, p.prior.covariance_H2_C};
  for (int k = 0; k < 2; ++k) {
    problem.AddResidualBlock(
        new ceres::AutoDiffCostFunction<r::PosePrior, 6, 7>(new r::PosePrior{
            r::pose_of(X_prior[k]), whitening_of(covariance_prior[k], fmt::format("X_{} (the prior)", k + 1))}),
        nullptr, p.X[k].values);
  }
  if (p.o.estimate_time_offset && p.o.time_offset_prior_sigma_s > 0.0) {
    problem.AddResidualBlock(new ceres::AutoDiffCostFunction<r::ScalarPrior, 1, 1>(
                                 new r::ScalarPrior{p.prior.time_offset_s, p.o.time_offset_prior_sigma_s}),
                             nullptr, &p.d);
  }

  p.gyro_intervals = 0;
  if (p.o.use_imu) {
    for (const auto& [device, samples] : p.in.imu) {
      if (samples && !samples->empty()) add_gyro(p, problem, device, *samples);
    }
  }
  return b;
}

ceres::Solver::Summary solve(ceres::Problem& problem, int max_iterations) {
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
  options.sparse_linear_algebra_library_type = ceres::SUITE_SPARSE;
  options.num_threads = 1;  // a run is the same for any thread count
  options.max_num_iterations = max_iterations;
  options.logging_type = ceres::SILENT;
  // Relative cost changes below 1e-10 move the estimate by far less than its sigma.
  options.function_tolerance = 1e-10;
  options.gradient_tolerance = 1e-12;
  options.parameter_tolerance = 1e-10;
  StopOnInterrupt stop;
  options.callbacks.push_back(&stop);
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  system::throw_if_interrupted();
  return summary;
}

/// Removes the observations beyond the gate (counted); returns how many.
long gate(Problem& p) {
  const double threshold = fusion::chi_square_quantile(p.o.gate_probability, 6.0);
  long removed = 0;
  for (size_t i = 0; i < p.exposures.size(); ++i) {
    Exposure& e = p.exposures[i];
    if (p.target_active[i]) {
      const Matrix6d W = whitening_of(p.target_covariance(e.observation), "a target observation");
      if (target_residual(p, i, W).squaredNorm() > threshold) {
        p.target_active[i] = false;
        ++p.rejected[refine_reason::kTargetGated];
        ++removed;
      }
    }
    for (int k = 0; k < 2; ++k) {
      if (!p.controller_active[k][i]) continue;
      const Vector6d error = r::controller_error(e.T_W_H[k], e.camera.values, p.X[k].values);
      const Vector6d w = p.tracker_whitening() / std::sqrt(e.interpolation_scale[k]);
      if (w.cwiseProduct(error).squaredNorm() > threshold) {
        p.controller_active[k][i] = false;
        ++p.rejected[refine_reason::controller(k + 1, "gated")];
        ++removed;
      }
    }
  }
  return removed;
}

void fill_statistics(Problem& p, const ceres::Solver::Summary& summary, RecordingRefinement& out) {
  out.chi2 = 2.0 * summary.final_cost;
  out.dof = summary.num_residuals_reduced - summary.num_effective_parameters_reduced;
  double t_sq = 0.0, r_sq = 0.0;
  for (size_t i = 0; i < p.exposures.size(); ++i) {
    if (!p.target_active[i]) continue;
    const Vector6d residual = target_residual(p, i, Matrix6d::Identity());
    t_sq += residual.head<3>().squaredNorm();
    r_sq += residual.tail<3>().squaredNorm();
    ++out.target_used;
  }
  if (out.target_used > 0) {
    out.target_rms_translation_m = std::sqrt(t_sq / static_cast<double>(out.target_used));
    out.target_rms_rotation_rad = std::sqrt(r_sq / static_cast<double>(out.target_used));
  }
  for (int k = 0; k < 2; ++k) {
    double ct = 0.0, cr = 0.0;
    for (size_t i = 0; i < p.exposures.size(); ++i) {
      if (!p.controller_active[k][i]) continue;
      const Vector6d error = r::controller_error(p.exposures[i].T_W_H[k], p.exposures[i].camera.values, p.X[k].values);
      ct += error.head<3>().squaredNorm();
      cr += error.tail<3>().squaredNorm();
      ++out.controller_used[k];
    }
    if (out.controller_used[k] > 0) {
      out.controller_rms_translation_m[k] = std::sqrt(ct / static_cast<double>(out.controller_used[k]));
      out.controller_rms_rotation_rad[k] = std::sqrt(cr / static_cast<double>(out.controller_used[k]));
    }
  }
}

[[noreturn]] void rank_deficient(const Problem& p) {
  throw DegenerateInputError(fmt::format(
      "refine: the covariance of X_1, X_2, T_W_B{} is rank deficient, so the recording does not determine them; {}",
      p.o.estimate_time_offset ? " and the time offset" : "",
      p.o.estimate_time_offset
          ? "the time offset needs the camera to move (and change direction) while it sees the target: give it a "
            "prior (--time-offset-sigma-ms) or keep it (--fix-time-offset)"
          : "check that the target is seen from more than one pose"));
}

/// The covariance of [X_1; X_2; T_W_B; d] at the solution, the camera poses and gyro
/// biases marginalised (marginal_covariance.h: what ceres::Covariance computes, whose
/// SuiteSparseQR rounds differently from run to run and whose single-threaded Eigen QR took
/// 870 s and 10 GB for a 10-minute recording), turned into the body frames.
void fill_covariance(Problem& p, ceres::Problem& problem, RecordingRefinement& out) {
  std::vector<double*> wanted = {p.X[0].values, p.X[1].values, p.W_B.values};
  if (p.o.estimate_time_offset) wanted.push_back(&p.d);
  const int n = p.o.estimate_time_offset ? 19 : 18;
  std::vector<double*> others;
  for (Exposure& e : p.exposures) others.push_back(e.camera.values);
  for (auto& [device, segments] : p.biases) {
    for (auto& [segment, b] : segments) {
      if (problem.HasParameterBlock(b.data())) others.push_back(b.data());
    }
  }
  const std::optional<Eigen::MatrixXd> tangent = marginal_covariance(problem, wanted, others);
  if (!tangent) rank_deficient(p);
  Eigen::MatrixXd to_body = Eigen::MatrixXd::Zero(n, n);
  const Pose poses[3] = {p.X[0].pose(), p.X[1].pose(), p.W_B.pose()};
  for (int k = 0; k < 3; ++k) to_body.block<6, 6>(6 * k, 6 * k) = tangent_to_body(poses[k]);
  if (n == 19) to_body(18, 18) = 1.0;
  const Eigen::MatrixXd body = to_body * *tangent * to_body.transpose();
  out.covariance.topLeftCorner(n, n) = 0.5 * (body + body.transpose());
}

}  // namespace

void RecordingRefinementOptions::validate() const {
  check_positive("tracker.translation_sigma_m", tracker.translation_sigma_m);
  check_positive("tracker.rotation_sigma_rad", tracker.rotation_sigma_rad);
  check_non_negative("tracker.correlation_time_s", tracker.correlation_time_s);
  if (!(tracker.variance_scale >= 1.0) || !std::isfinite(tracker.variance_scale)) {
    throw InputError(
        fmt::format("refine.tracker.variance_scale = {} (expected a finite value >= 1)", tracker.variance_scale));
  }
  check_positive("gyro.noise_density_rad_s_sqrt_hz", gyro.noise_density_rad_s_sqrt_hz);
  check_positive("gyro.bias_walk_rad_s2_sqrt_hz", gyro.bias_walk_rad_s2_sqrt_hz);
  check_positive("gyro.initial_bias_sigma_rad_s", gyro.initial_bias_sigma_rad_s);
  check_positive("gyro_bias_segment_s", gyro_bias_segment_s);
  check_positive("max_imu_interval_s", max_imu_interval_s);
  check_positive("max_motion_interval_s", max_motion_interval_s);
  check_positive("vision_translation_sigma_m", vision_translation_sigma_m);
  check_positive("vision_rotation_sigma_deg", vision_rotation_sigma_deg);
  check_positive("max_tracking_gap_s", max_tracking_gap_s);
  check_positive("max_time_offset_change_s", max_time_offset_change_s);
  check_non_negative("time_offset_prior_sigma_s", time_offset_prior_sigma_s);
  if (robust_loss != "huber" && robust_loss != "cauchy" && robust_loss != "none") {
    throw InputError(fmt::format("refine.robust_loss = '{}' (expected huber, cauchy or none)", robust_loss));
  }
  check_positive("robust_scale", robust_scale);
  if (!(gate_probability > 0.0 && gate_probability < 1.0)) {
    throw InputError(fmt::format("refine.gate_probability = {} (expected a probability in (0, 1))", gate_probability));
  }
  if (max_iterations < 1) {
    throw InputError(fmt::format("refine.max_iterations = {} (expected at least 1)", max_iterations));
  }
}

RecordingRefinement refine_from_recording(const RecordingObservations& observations, const RefinementPrior& prior,
                                          const RecordingRefinementOptions& options) {
  options.validate();
  if (!observations.controller_1 || !observations.controller_2 || !observations.target_in_camera) {
    throw std::invalid_argument("refine_from_recording: controller and target streams are required");
  }
  if (observations.target_covariances &&
      observations.target_covariances->size() != observations.target_in_camera->size()) {
    throw std::invalid_argument("refine_from_recording: one covariance per target observation");
  }
  if (observations.target_in_camera->empty()) {
    throw InputError(
        "refine: the target is seen in none of the images (expected target observations: nothing to "
        "refine from)");
  }
  whitening_of(prior.covariance_H1_C, "X_1 (the prior)");
  whitening_of(prior.covariance_H2_C, "X_2 (the prior)");

  Problem p(observations, prior, options);
  p.X[0] = PoseBlock(prior.T_H1_C);
  p.X[1] = PoseBlock(prior.T_H2_C);
  p.d = prior.time_offset_s;
  make_exposures(p);

  RecordingRefinement out;
  out.images = static_cast<long>(p.exposures.size());
  for (const auto& [reason, count] : p.rejected) {
    if (reason == refine_reason::kImageNoTracking || reason == refine_reason::kTargetNoTracking) out.images += count;
  }
  // 1. Robust solve from the prior; 2. the gate; 3. the Gaussian solve without the loss.
  Built first = build(p, true);
  const ceres::Solver::Summary summary_1 = solve(*first.problem, options.max_iterations);
  first.problem.reset();
  gate(p);
  Built second = build(p, false);
  const ceres::Solver::Summary summary_2 = solve(*second.problem, options.max_iterations);

  out.T_H1_C = p.X[0].pose();
  out.T_H2_C = p.X[1].pose();
  out.T_W_B = p.W_B.pose();
  out.time_offset_s = p.d;
  out.time_offset_estimated = options.estimate_time_offset;
  out.exposures = static_cast<long>(p.exposures.size());
  out.iterations = static_cast<int>(summary_1.iterations.size() + summary_2.iterations.size());
  out.converged = summary_2.termination_type == ceres::CONVERGENCE;
  out.gyro_intervals = p.gyro_intervals;
  out.target_without_motion = p.target_without_motion;
  out.rejected = p.rejected;
  for (const auto& [device, samples] : observations.imu) {
    if (!options.use_imu || !samples) continue;
    const long used = p.imu_used.count(device) ? p.imu_used.at(device) : 0;
    out.imu_samples_used += used;
    const long outside = static_cast<long>(samples->size()) - used;
    if (outside > 0) out.rejected[refine_reason::imu(device, "outside_exposures")] = outside;
    auto& segments = p.biases[device];
    if (segments.empty()) continue;
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (const auto& [segment, b] : segments) sum += Eigen::Vector3d(b[0], b[1], b[2]);
    out.mean_gyro_bias_rad_s[device] = sum / static_cast<double>(segments.size());
  }
  fill_statistics(p, summary_2, out);
  fill_covariance(p, *second.problem, out);
  return out;
}

}  // namespace camstick::handeye
