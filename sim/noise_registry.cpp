// The built-in tracker noise profiles. A new profile is one class and one add() line.
#include <cmath>

#include "core/geometry/se3.h"
#include "sim/noise.h"

namespace camstick::sim {
namespace {

constexpr double kDeg = M_PI / 180.0;

class NoNoise : public TrackerNoiseModel {
 public:
  std::optional<PoseSample> measure(const PoseSample& truth, NoiseStreams&) override { return truth; }
  std::optional<GaussianPoseNoise> gaussian() const override { return GaussianPoseNoise{}; }
};

/// The paper's model: zero-mean Gaussian per axis as a body-frame perturbation,
/// independent between samples and devices.
class PaperNoise : public TrackerNoiseModel {
 public:
  explicit PaperNoise(const GaussianPoseNoise& noise) : noise_(noise) {}
  std::optional<PoseSample> measure(const PoseSample& truth, NoiseStreams& streams) override {
    PoseSample measured = truth;
    measured.T_W_H = perturb_pose(truth.T_W_H, noise_, streams.stream("paper.translation"),
                                  streams.stream("paper.rotation"));
    return measured;
  }
  std::optional<GaussianPoseNoise> gaussian() const override { return noise_; }

 private:
  GaussianPoseNoise noise_;
};

}  // namespace

/// Reads {translation_sigma_m, rotation_sigma_deg}, with the paper's 1 mm and 0.1 deg
/// as defaults.
GaussianPoseNoise read_gaussian_pose_noise(io::YamlMap& params) {
  GaussianPoseNoise noise;
  noise.translation_sigma_m = params.number_or("translation_sigma_m", 0.001, 0.0, 1.0);
  noise.rotation_sigma_rad = params.number_or("rotation_sigma_deg", 0.1, 0.0, 90.0) * kDeg;
  return noise;
}

const NoiseRegistry& NoiseRegistry::builtin() {
  static const NoiseRegistry registry = [] {
    NoiseRegistry r;
    r.add("none", [](io::YamlMap&) { return std::make_unique<NoNoise>(); });
    r.add("paper", [](io::YamlMap& params) {
      return std::make_unique<PaperNoise>(read_gaussian_pose_noise(params));
    });
    return r;
  }();
  return registry;
}

}  // namespace camstick::sim
