#pragma once
// Shared checks of the closed-form solvers against the truth and against OpenCV.
#include <gtest/gtest.h>

#include <string>

#include "core/geometry/pose_ops.h"
#include "core/handeye/opencv_solvers.h"
#include "core/handeye/solver.h"
#include "tests/core/handeye/synthetic_samples.h"

namespace camstick::handeye::testing {

/// The paper's noise: 1 mm and 0.1 deg per axis on every controller and target pose.
inline SyntheticSpec paper_noise_spec(std::uint64_t seed, int samples = 50) {
  SyntheticSpec spec;
  spec.samples = samples;
  spec.seed = seed;
  spec.tracker_translation_sigma_m = 0.001;
  spec.tracker_rotation_sigma_deg = 0.1;
  spec.vision_translation_sigma_m = 0.001;
  spec.vision_rotation_sigma_deg = 0.1;
  return spec;
}

/// Every pair kept, as OpenCV keeps them, so both solve the same equations.
inline MotionCheckOptions all_pairs() {
  MotionCheckOptions options;
  options.min_pair_rotation_deg = 0.0;
  return options;
}

inline void expect_recovers_truth(const std::string& solver, double rotation_amplitude_deg) {
  SyntheticSpec spec;
  spec.rotation_amplitude_deg = rotation_amplitude_deg;
  const SyntheticTruth truth;
  const auto samples = make_samples(spec, truth);
  for (int k = 1; k <= 2; ++k) {
    const SolveResult r = solve_handeye(controller_poses(samples, k), target_poses(samples), solver, all_pairs());
    const PoseError e = pose_error(k == 1 ? truth.X_1 : truth.X_2, r.X);
    // Noise-free data: only rounding remains (1e-15 observed); 1e-9 leaves room for
    // the conditioning of 1225 stacked equations.
    EXPECT_LT(e.translation_m, 1e-9) << solver << " controller " << k;
    EXPECT_LT(e.rotation_rad, 1e-9) << solver << " controller " << k;
  }
}

/// Ours against OpenCV's method on the same samples: noise-free to 1e-9; with the
/// paper's noise, the difference must stay below a thousandth of the error that the
/// noise itself causes (OpenCV's result against the truth) -- the two then solve the
/// same least-squares problem, and anything larger would be a different estimator.
inline void expect_agrees_with_opencv(const std::string& solver, OpenCvMethod method) {
  const SyntheticTruth truth;
  {
    SyntheticSpec spec;
    const auto samples = make_samples(spec, truth);
    const Pose ours = solve_handeye(controller_poses(samples, 1), target_poses(samples), solver, all_pairs()).X;
    const Pose theirs = solve_opencv(controller_poses(samples, 1), target_poses(samples), method);
    const PoseError d = pose_error(theirs, ours);
    EXPECT_LT(d.translation_m, 1e-9);
    EXPECT_LT(d.rotation_rad, 1e-9);
  }
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const auto samples = make_samples(paper_noise_spec(seed), truth);
    for (int k = 1; k <= 2; ++k) {
      const Pose ours = solve_handeye(controller_poses(samples, k), target_poses(samples), solver, all_pairs()).X;
      const Pose theirs = solve_opencv(controller_poses(samples, k), target_poses(samples), method);
      const PoseError noise_effect = pose_error(k == 1 ? truth.X_1 : truth.X_2, theirs);
      const PoseError d = pose_error(theirs, ours);
      EXPECT_LT(d.translation_m, 1e-3 * noise_effect.translation_m) << "seed " << seed << " controller " << k;
      EXPECT_LT(d.rotation_rad, 1e-3 * noise_effect.rotation_rad) << "seed " << seed << " controller " << k;
    }
  }
}

}  // namespace camstick::handeye::testing
