#pragma once
// Synthetic hand-eye samples for the tests: a camera looking at a fixed target from
// poses spread about three (or fewer) axes, two controllers rigidly attached, and
// body-frame Gaussian noise on every controller and target pose (the simulator's
// convention). Draws come from sim::make_stream, so every test is reproducible.
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "core/geometry/se3.h"
#include "core/geometry/so3.h"
#include "core/handeye/sample.h"
#include "core/units.h"
#include "sim/random_streams.h"

namespace camstick::handeye::testing {

constexpr double kDeg = units::kRadPerDeg;

enum class Motion { kThreeAxes, kOneAxis, kPureTranslation };

struct SyntheticSpec {
  int samples = 50;
  Motion motion = Motion::kThreeAxes;
  double rotation_amplitude_deg = 20.0;  ///< uniform in +-amplitude per axis
  double translation_amplitude_m = 0.1;  ///< uniform in +-amplitude per axis
  double tracker_translation_sigma_m = 0.0, tracker_rotation_sigma_deg = 0.0;
  double vision_translation_sigma_m = 0.0, vision_rotation_sigma_deg = 0.0;
  std::uint64_t seed = 1;
};

/// The true geometry, close to the paper's stick: controllers 0.26 m to either side,
/// the camera 0.9 m below, target 0.6 m in front of the camera.
struct SyntheticTruth {
  Pose X_1 = se3::from_rt(so3::exp(Eigen::Vector3d(0.3, -1.2, 0.4)), Eigen::Vector3d(0.263, 0.02, -0.9));
  Pose X_2 = se3::from_rt(so3::exp(Eigen::Vector3d(-2.1, 0.5, 0.2)), Eigen::Vector3d(-0.263, -0.01, -0.9));
  Pose T_W_B = se3::from_rt(so3::exp(Eigen::Vector3d(0.0, 0.0, 0.5)), Eigen::Vector3d(-1.1, -0.5, 0.0));
  Pose T_B_C0 = se3::from_rt(so3::exp(Eigen::Vector3d(2.2, 0.1, 0.3)), Eigen::Vector3d(0.35, 0.35, 0.3));
};

inline Pose perturb(const Pose& T, double sigma_t, double sigma_r_deg, std::mt19937_64& rng) {
  Vector6d xi;
  for (int i = 0; i < 3; ++i) xi(i) = sigma_t * sim::standard_normal(rng);
  for (int i = 3; i < 6; ++i) xi(i) = sigma_r_deg * kDeg * sim::standard_normal(rng);
  return T * se3::exp(xi);
}

inline double uniform(std::mt19937_64& rng, double amplitude) { return amplitude * (2.0 * sim::uniform01(rng) - 1.0); }

/// Samples at t_s = k (s), noise-free when all sigmas are 0.
inline std::vector<HandEyeSample> make_samples(const SyntheticSpec& spec, const SyntheticTruth& truth = {}) {
  std::mt19937_64 motion = sim::make_stream(spec.seed, "test.motion", 0);
  std::mt19937_64 noise = sim::make_stream(spec.seed, "test.noise", 0);
  std::vector<HandEyeSample> out;
  for (int k = 0; k < spec.samples; ++k) {
    Eigen::Vector3d phi = Eigen::Vector3d::Zero();
    const double a = spec.rotation_amplitude_deg * kDeg;
    if (spec.motion == Motion::kThreeAxes)
      phi = Eigen::Vector3d(uniform(motion, a), uniform(motion, a), uniform(motion, a));
    if (spec.motion == Motion::kOneAxis) phi = Eigen::Vector3d(0.0, 0.0, uniform(motion, a));
    const Eigen::Vector3d dt(uniform(motion, spec.translation_amplitude_m),
                             uniform(motion, spec.translation_amplitude_m),
                             uniform(motion, spec.translation_amplitude_m));
    const Pose T_W_C = truth.T_W_B * truth.T_B_C0 * se3::from_rt(so3::exp(phi), dt);
    HandEyeSample s;
    s.t_s = k;
    s.T_W_H1 =
        perturb(T_W_C * truth.X_1.inverse(), spec.tracker_translation_sigma_m, spec.tracker_rotation_sigma_deg, noise);
    s.T_W_H2 =
        perturb(T_W_C * truth.X_2.inverse(), spec.tracker_translation_sigma_m, spec.tracker_rotation_sigma_deg, noise);
    s.T_C_B =
        perturb(T_W_C.inverse() * truth.T_W_B, spec.vision_translation_sigma_m, spec.vision_rotation_sigma_deg, noise);
    out.push_back(s);
  }
  return out;
}

inline std::vector<Pose> controller_poses(const std::vector<HandEyeSample>& samples, int controller) {
  std::vector<Pose> out;
  for (const auto& s : samples) out.push_back(controller == 1 ? s.T_W_H1 : s.T_W_H2);
  return out;
}

inline std::vector<Pose> target_poses(const std::vector<HandEyeSample>& samples) {
  std::vector<Pose> out;
  for (const auto& s : samples) out.push_back(s.T_C_B);
  return out;
}

}  // namespace camstick::handeye::testing
