#include "sim/noise.h"

#include <fmt/format.h>

#include "core/errors.h"
#include "core/geometry/se3.h"
#include "sim/random_streams.h"

namespace camstick::sim {

std::mt19937_64& NoiseStreams::stream(const std::string& source) {
  auto it = streams_.find(source);
  if (it == streams_.end()) it = streams_.emplace(source, make_stream(seed_, source, device_)).first;
  return it->second;
}

void NoiseRegistry::add(const std::string& profile, NoiseFactory factory) {
  factories_[profile] = std::move(factory);
}

std::unique_ptr<TrackerNoiseModel> NoiseRegistry::create(const std::string& profile,
                                                         io::YamlMap& params) const {
  const auto it = factories_.find(profile);
  if (it == factories_.end()) {
    params.fail("profile", "'" + profile + "'", fmt::format("one of: {}", fmt::join(profiles(), ", ")));
  }
  auto model = it->second(params);
  params.finish();
  return model;
}

std::vector<std::string> NoiseRegistry::profiles() const {
  std::vector<std::string> names;
  for (const auto& [name, factory] : factories_) names.push_back(name);
  return names;
}

std::unique_ptr<TrackerNoiseModel> make_tracker_noise(const Scenario& scenario) {
  io::YamlMap params(scenario.tracker_noise.params, scenario.tracker_noise.file,
                     scenario.tracker_noise.prefix);
  params.string("profile");
  return NoiseRegistry::builtin().create(scenario.tracker_noise.kind, params);
}

Pose perturb_pose(const Pose& T, const GaussianPoseNoise& noise, std::mt19937_64& translation_stream,
                  std::mt19937_64& rotation_stream) {
  Vector6d xi;
  for (int k = 0; k < 3; ++k) xi[k] = noise.translation_sigma_m * standard_normal(translation_stream);
  for (int k = 3; k < 6; ++k) xi[k] = noise.rotation_sigma_rad * standard_normal(rotation_stream);
  return T * se3::exp(xi);
}

}  // namespace camstick::sim
