#pragma once
/// The `lighthouse` tracker noise profile: each controller's poses come from a simulated
/// Vive tracker (lighthouse_tracker.h) in the scenario's `world:` (or the paper's default
/// layout), so its errors are anisotropic and depend on where the stick is and what is
/// occluded, and its dropouts come from geometry. Keys of the `tracker_noise:` section:
///   generation: 1 (first-generation stations; the only one modelled), rotor_hz (Hz),
///   timing_jitter_s (s), max_incidence_deg, lost_after_s (s),
///   constellation: {preset: vive_controller} | {diodes: [[px,py,pz,nx,ny,nz], ...]}.
/// The IMU is the scenario's `imu:` section (the same samples as the dataset's IMU
/// stream) or the defaults of sim/imu/imu_model.h.
#include <memory>

#include "core/io/yaml_map.h"
#include "sim/lighthouse/lighthouse_tracker.h"
#include "sim/noise.h"
#include "sim/world/world_config.h"

namespace camstick::sim::lighthouse {

std::unique_ptr<TrackerNoiseModel> make_lighthouse_noise(io::YamlMap& params);

/// The tracker's options from a `lighthouse` section's keys (the caller finishes `params`).
TrackerOptions read_tracker_options(io::YamlMap& params);
/// The options of the scenario's tracker_noise section with the scenario's IMU (InputError
/// when its profile is not `lighthouse`), for experiments that look at the geometry.
TrackerOptions tracker_options(const Scenario& scenario);
/// The scenario's `world:` section, or the paper's default world without one.
world::WorldConfig scenario_world(const Scenario& scenario);
/// The scenario's stick frames T_S_H1, T_S_H2, T_S_C.
world::StickFrames stick_frames(const Scenario& scenario);

}  // namespace camstick::sim::lighthouse
