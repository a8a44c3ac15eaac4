// The built-in tracker noise profiles. A new profile is one class and one add() line.
// Every profile draws its white part from the streams "paper.translation" and
// "paper.rotation", so that switching profile keeps the white noise sample for sample.
#include <cmath>

#include "core/units.h"
#include "core/geometry/se3.h"
#include "sim/lighthouse/lighthouse_noise.h"
#include "sim/noise.h"
#include "sim/random_streams.h"

namespace camstick::sim {
namespace {

constexpr double kDeg = units::kRadPerDeg;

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

/// Paper noise plus a slowly wandering bias: a body-frame random walk per axis, as an
/// imperfect lighthouse calibration or IMU integration produces between corrections.
class DriftNoise : public TrackerNoiseModel {
 public:
  DriftNoise(const GaussianPoseNoise& white, double translation_walk, double rotation_walk)
      : white_(white), translation_walk_(translation_walk), rotation_walk_(rotation_walk) {}
  std::optional<PoseSample> measure(const PoseSample& truth, NoiseStreams& streams) override {
    const double dt = last_t_ ? std::max(0.0, truth.t_s - *last_t_) : 0.0;
    last_t_ = truth.t_s;
    std::mt19937_64& walk = streams.stream("drift.walk");
    for (int k = 0; k < 6; ++k) {
      const double rate = k < 3 ? translation_walk_ : rotation_walk_;
      bias_[k] += rate * std::sqrt(dt) * standard_normal(walk);
    }
    PoseSample measured = truth;
    measured.T_W_H = perturb_pose(truth.T_W_H * se3::exp(bias_), white_, streams.stream("paper.translation"),
                                  streams.stream("paper.rotation"));
    return measured;
  }
  std::optional<GaussianPoseNoise> gaussian() const override { return white_; }

 private:
  GaussianPoseNoise white_;
  double translation_walk_, rotation_walk_;  // m/sqrt(s), rad/sqrt(s)
  Vector6d bias_ = Vector6d::Zero();
  std::optional<double> last_t_;
};

/// Paper noise plus rare jumps: with probability `probability` per sample the pose is
/// displaced by a fixed translation and rotation magnitude in a random direction (a
/// reflection or a lost lighthouse sweep).
class OutlierNoise : public TrackerNoiseModel {
 public:
  OutlierNoise(const GaussianPoseNoise& white, double probability, double translation_m, double rotation_rad)
      : white_(white), probability_(probability), translation_m_(translation_m), rotation_rad_(rotation_rad) {}
  std::optional<PoseSample> measure(const PoseSample& truth, NoiseStreams& streams) override {
    PoseSample measured = truth;
    measured.T_W_H = perturb_pose(truth.T_W_H, white_, streams.stream("paper.translation"),
                                  streams.stream("paper.rotation"));
    std::mt19937_64& rng = streams.stream("outliers");
    const double draw = uniform01(rng);
    Eigen::Vector3d direction_t, direction_r;
    for (int k = 0; k < 3; ++k) direction_t[k] = standard_normal(rng);
    for (int k = 0; k < 3; ++k) direction_r[k] = standard_normal(rng);
    if (draw < probability_) {
      Vector6d jump;
      jump << translation_m_ * direction_t.normalized(), rotation_rad_ * direction_r.normalized();
      measured.T_W_H = measured.T_W_H * se3::exp(jump);
    }
    return measured;
  }
  std::optional<GaussianPoseNoise> gaussian() const override { return white_; }

 private:
  GaussianPoseNoise white_;
  double probability_, translation_m_, rotation_rad_;
};

/// Paper noise plus dropouts: a two-state Markov chain with exponential holding times
/// (mean time between dropouts, mean dropout duration); samples in a dropout are not
/// delivered, as when a controller loses the lighthouses' sight.
class DropoutNoise : public TrackerNoiseModel {
 public:
  DropoutNoise(const GaussianPoseNoise& white, double mean_between_s, double mean_duration_s)
      : white_(white), mean_between_s_(mean_between_s), mean_duration_s_(mean_duration_s) {}
  std::optional<PoseSample> measure(const PoseSample& truth, NoiseStreams& streams) override {
    std::mt19937_64& chain = streams.stream("dropouts");
    const auto exponential = [&](double mean) { return -mean * std::log(1.0 - uniform01(chain)); };
    if (!next_switch_s_) next_switch_s_ = truth.t_s + exponential(mean_between_s_);
    while (truth.t_s >= *next_switch_s_) {
      dropped_ = !dropped_;
      *next_switch_s_ += exponential(dropped_ ? mean_duration_s_ : mean_between_s_);
    }
    // The white noise streams advance for every sample, so that the delivered samples
    // carry the same noise as without dropouts.
    const Pose noisy = perturb_pose(truth.T_W_H, white_, streams.stream("paper.translation"),
                                    streams.stream("paper.rotation"));
    if (dropped_) return std::nullopt;
    PoseSample measured = truth;
    measured.T_W_H = noisy;
    return measured;
  }
  std::optional<GaussianPoseNoise> gaussian() const override { return white_; }

 private:
  GaussianPoseNoise white_;
  double mean_between_s_, mean_duration_s_;
  bool dropped_ = false;
  std::optional<double> next_switch_s_;
};

/// The reduced real-tracker model (noise.h, CorrelatedPoseNoise).
class CorrelatedNoise : public TrackerNoiseModel {
 public:
  explicit CorrelatedNoise(const CorrelatedPoseNoise& noise) : noise_(noise) {
    sigma_ << Eigen::Vector3d::Constant(noise.translation_sigma_m), noise.tilt_sigma_rad, noise.tilt_sigma_rad,
        noise.yaw_sigma_rad;
  }

  std::optional<PoseSample> measure(const PoseSample& truth, NoiseStreams& streams) override {
    std::mt19937_64& rng = streams.stream("vive_real.markov");
    // Stationary from the first sample on: x_0 ~ N(0, sigma^2).
    const double a = last_t_ ? std::exp(-std::max(0.0, truth.t_s - *last_t_) / noise_.correlation_time_s) : 0.0;
    const double b = std::sqrt(1.0 - a * a);
    for (int k = 0; k < 6; ++k) state_[k] = a * state_[k] + b * sigma_[k] * standard_normal(rng);
    last_t_ = truth.t_s;
    PoseSample measured = truth;
    measured.T_W_H = truth.T_W_H * se3::exp(state_);
    return measured;
  }
  // Not white: no closed form of the paper's kind applies.
  std::optional<GaussianPoseNoise> gaussian() const override { return std::nullopt; }

 private:
  CorrelatedPoseNoise noise_;
  Vector6d sigma_, state_ = Vector6d::Zero();
  std::optional<double> last_t_;
};

}  // namespace

std::unique_ptr<TrackerNoiseModel> make_correlated_noise(const CorrelatedPoseNoise& noise) {
  return std::make_unique<CorrelatedNoise>(noise);
}

CorrelatedPoseNoise read_correlated_noise(io::YamlMap& params) {
  CorrelatedPoseNoise n;
  n.translation_sigma_m = params.number("translation_sigma_m", 0.0, 1.0);
  n.tilt_sigma_rad = params.number("tilt_sigma_deg", 0.0, 90.0) * kDeg;
  n.yaw_sigma_rad = params.number("yaw_sigma_deg", 0.0, 90.0) * kDeg;
  n.correlation_time_s = params.number("correlation_time_s", 1e-6, 1e6);
  return n;
}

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
    r.add("drift", [](io::YamlMap& params) {
      const GaussianPoseNoise white = read_gaussian_pose_noise(params);
      return std::make_unique<DriftNoise>(white, params.number("translation_walk_m_per_sqrt_s", 0.0, 1.0),
                                          params.number("rotation_walk_deg_per_sqrt_s", 0.0, 90.0) * kDeg);
    });
    r.add("outliers", [](io::YamlMap& params) {
      const GaussianPoseNoise white = read_gaussian_pose_noise(params);
      return std::make_unique<OutlierNoise>(white, params.number("probability", 0.0, 1.0),
                                            params.number("jump_translation_m", 0.0, 10.0),
                                            params.number("jump_rotation_deg", 0.0, 180.0) * kDeg);
    });
    r.add("dropouts", [](io::YamlMap& params) {
      const GaussianPoseNoise white = read_gaussian_pose_noise(params);
      return std::make_unique<DropoutNoise>(white, params.number("mean_time_between_s", 1e-3, 1e6),
                                            params.number("mean_duration_s", 1e-3, 1e6));
    });
    r.add("lighthouse", lighthouse::make_lighthouse_noise);
    r.add("vive-real", [](io::YamlMap& params) { return make_correlated_noise(read_correlated_noise(params)); });
    return r;
  }();
  return registry;
}

}  // namespace camstick::sim
