#pragma once
/// Tracker noise profiles: a registry of models that turn a true controller pose into a
/// measured one. `none` passes the truth; `paper` adds zero-mean Gaussian noise per axis
/// as a body-frame perturbation T_meas = T_true * exp([rho; phi]) (default 1 mm and
/// 0.1 deg); `drift` adds a body-frame random-walk bias (translation_walk_m_per_sqrt_s,
/// rotation_walk_deg_per_sqrt_s); `outliers` adds jumps of fixed size (jump_translation_m,
/// jump_rotation_deg) with a per-sample probability; `dropouts` withholds samples in
/// exponentially distributed outages (mean_time_between_s, mean_duration_s). Profiles
/// live in sim/noise_registry.cpp; each draws only from its own named streams. `lighthouse`
/// is the physical tracker of sim/lighthouse/lighthouse_noise.h (sweeps through the Bullet
/// scene, the pose solver and the controller's IMU). `vive-real` is a reduced model of the
/// real tracker fitted to the paper's real tables (CorrelatedPoseNoise below; the fit is
/// experiment E9).
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "core/io/yaml_map.h"
#include "core/stream/pose_sample.h"
#include "sim/scenario.h"

namespace camstick::sim {

/// Per-axis standard deviations of a Gaussian body-frame perturbation, for the
/// closed-form predictions of the reports.
struct GaussianPoseNoise {
  double translation_sigma_m = 0.0;  ///< per axis (m)
  double rotation_sigma_rad = 0.0;   ///< per axis (rad)
};

/// The random streams one model of one device may draw from.
class NoiseStreams {
 public:
  NoiseStreams(std::uint64_t dataset_seed, int device) : seed_(dataset_seed), device_(device) {}
  /// The stream named `source` ("paper.translation", ...) of this device, created on first use.
  std::mt19937_64& stream(const std::string& source);
  int device() const { return device_; }

 private:
  std::uint64_t seed_;
  int device_;
  std::map<std::string, std::mt19937_64> streams_;
};

class Motion;

/// What a physical model needs beyond one device's true pose: the whole scenario (its
/// world, stick and IMU sections), the stick's motion and the dataset.
struct NoiseContext {
  const Scenario& scenario;
  const Motion& motion;
  int device = 1;
  std::uint64_t dataset_seed = 0;
  double duration_s = 0.0;
};

/// A noise model of one device. measure() is called once per true sample, in time
/// order; it returns the measured sample (valid may be false), or nullopt when the
/// sample is not delivered at all (a dropout).
class TrackerNoiseModel {
 public:
  virtual ~TrackerNoiseModel() = default;
  virtual std::optional<PoseSample> measure(const PoseSample& truth, NoiseStreams& streams) = 0;
  /// The Gaussian part of the model, when it has one (nullopt for models without a
  /// closed form).
  virtual std::optional<GaussianPoseNoise> gaussian() const { return std::nullopt; }
  /// Called once before the first measure() of a dataset; models that only perturb the
  /// given pose ignore it (InputError when the context contradicts the model).
  virtual void attach(const NoiseContext& context) {}
  /// A tracker that fuses an IMU into the poses measure() returns (`lighthouse`) also
  /// solves poses from its optical data alone: the ones solved since the last call, in
  /// time order, stamped at the time each refers to, with their covariance (the dataset's
  /// tracking/optical_<d>.csv). Empty for the other models.
  virtual std::vector<PoseSample> take_optical_fixes() { return {}; }
};

/// Builds a model from its section (params read strictly; finish() is called by the registry).
using NoiseFactory = std::function<std::unique_ptr<TrackerNoiseModel>(io::YamlMap& params)>;

class NoiseRegistry {
 public:
  /// The registry with camstick's built-in profiles.
  static const NoiseRegistry& builtin();
  void add(const std::string& profile, NoiseFactory factory);
  /// Builds profile `profile` from `params` (the section, whose `profile` key is read
  /// already); InputError names the unknown profile and the known ones.
  std::unique_ptr<TrackerNoiseModel> create(const std::string& profile, io::YamlMap& params) const;
  std::vector<std::string> profiles() const;

 private:
  std::map<std::string, NoiseFactory> factories_;
};

/// Reads a Gaussian pose noise section {translation_sigma_m (m), rotation_sigma_deg
/// (deg)}, defaulting to the paper's 1 mm and 0.1 deg per axis.
GaussianPoseNoise read_gaussian_pose_noise(io::YamlMap& params);

/// The `vive-real` profile: a body-frame error that is a first-order Gauss-Markov process
/// per axis (the output of a tracker's own filter is correlated in time, unlike the
/// paper's white noise), stationary, with standard deviations per axis of H: translation
/// (m, all three axes), tilt (rad, about H's x and y) and yaw (rad, about H's z, the
/// controller's vertical axis), and correlation time tau (s): between samples dt apart
/// x' = a x + sqrt(1 - a^2) sigma n, a = exp(-dt / tau). Keys: translation_sigma_m,
/// tilt_sigma_deg, yaw_sigma_deg, correlation_time_s.
struct CorrelatedPoseNoise {
  double translation_sigma_m = 0.0;
  double tilt_sigma_rad = 0.0, yaw_sigma_rad = 0.0;
  double correlation_time_s = 0.0;
};
std::unique_ptr<TrackerNoiseModel> make_correlated_noise(const CorrelatedPoseNoise& noise);
/// The four keys above from a `vive-real` section (the caller finishes `params`).
CorrelatedPoseNoise read_correlated_noise(io::YamlMap& params);

/// Builds the scenario's tracker noise model for one device (InputError on a bad section).
std::unique_ptr<TrackerNoiseModel> make_tracker_noise(const Scenario& scenario);

/// Applies a body-frame Gaussian perturbation with the given per-axis sigmas, drawing
/// rho from `translation_stream` and phi from `rotation_stream`.
Pose perturb_pose(const Pose& T, const GaussianPoseNoise& noise, std::mt19937_64& translation_stream,
                  std::mt19937_64& rotation_stream);

}  // namespace camstick::sim
