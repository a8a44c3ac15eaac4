#pragma once
/// What the renderer draws besides the geometry: the water, the light, the tank, the
/// seabed and the sensor, read strictly from a scenario's `render:` section:
///   render:
///     supersampling: 3        # k x k rays per pixel (box filter), 1..8
///     water: {preset: clear}  # air | clear | dyed_scattering, each key overridable:
///                             #   attenuation_per_m: [r, g, b]  beam attenuation c (1/m)
///                             #   scattering_per_m: [r, g, b]   scattering b <= c (1/m)
///                             #   downwelling_per_m: [r, g, b]  diffuse attenuation K_d (1/m)
///                             #   phase_g: 0.8                  Henyey-Greenstein asymmetry
///     sun: {irradiance: [r, g, b]}   # homogeneous light from above; absent = off
///     lights:                        # co-moving lights, fixed in the camera frame C
///       - {T_C_L: {t: [0.15, 0, 0], rpy_deg: [0, 0, 0]}, intensity: [r, g, b],
///          beam_half_angle_deg: 40}  # L's z-axis is the beam axis
///     seabed: {feature_size_m: 0.04, seed: 7}   # procedural floor texture; absent = plain
///     sensor: {exposure: 1.0, noise_sigma: 0.0, blur_sigma_px: 0.0, encoding: linear}
///     tank: {size_m: [2.2, 1.0, 0.8], water_level_m: 0.8}
///     target_build_error: {yz: {t: [...], rpy_deg: [...]}}   # per face, in F (m, deg)
/// Radiometric quantities are in arbitrary linear units: a white (albedo 0.85) surface
/// under sun irradiance E on a floor in air has radiance 0.85 E / pi, and the sensor maps
/// exposure * radiance 1.0 to full scale. Absent keys take the defaults below (in air,
/// sun of irradiance pi, no lights, plain floor).
#include <map>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "core/geometry/types.h"
#include "core/vision/target_model.h"

namespace camstick::render {

/// Inherent optical properties of the water (per channel r, g, b; 1/m).
struct WaterOptions {
  std::string preset = "air";
  Eigen::Vector3d attenuation_per_m = Eigen::Vector3d::Zero();  ///< beam attenuation c = a + b
  Eigen::Vector3d scattering_per_m = Eigen::Vector3d::Zero();   ///< scattering coefficient b
  Eigen::Vector3d downwelling_per_m = Eigen::Vector3d::Zero();  ///< K_d of the sun light with depth
  double phase_g = 0.8;  ///< Henyey–Greenstein asymmetry of the scattering phase function
  bool in_air() const { return attenuation_per_m.isZero() && scattering_per_m.isZero(); }
};

/// The named presets: "air" (nothing), "clear" (clear fresh water) and
/// "dyed_scattering" (the paper's tank with dye and Maaloxan). Throws InputError for
/// another name (naming `context`).
WaterOptions water_preset(const std::string& name, const std::string& context);

struct SunOptions {
  bool enabled = true;
  Eigen::Vector3d irradiance = Eigen::Vector3d::Constant(M_PI);  ///< at the water surface
};

struct LightOptions {
  Pose T_C_L = Pose::Identity();  ///< light frame in the camera frame; beam along z_L (m)
  Eigen::Vector3d intensity = Eigen::Vector3d::Constant(1.0);  ///< on the beam axis (per sr)
  double beam_half_angle_deg = 40.0;  ///< angle off axis where the intensity halves (deg)
};

struct SeabedOptions {
  bool enabled = false;
  double feature_size_m = 0.04;  ///< size of the largest texture features (m)
  std::uint64_t seed = 1;
};

struct SensorOptions {
  double exposure = 1.0;      ///< radiance (linear units) that maps to full scale is 1/exposure
  double noise_sigma = 0.0;   ///< Gaussian noise std, fraction of full scale (linear)
  double blur_sigma_px = 0.0; ///< Gaussian blur of the image (px); 0 = none
  std::string encoding = "linear";  ///< "linear" (like the paper's RAW images) or "srgb" 8-bit output
};

struct TankOptions {
  Eigen::Vector3d size_m{2.2, 1.0, 0.8};  ///< x, y extent and depth; floor z = 0, centred at x = y = 0
  double water_level_m = 0.8;             ///< water surface height above the floor (m)
};

struct RenderOptions {
  int supersampling = 3;
  WaterOptions water;
  SunOptions sun;
  std::vector<LightOptions> lights;
  SeabedOptions seabed;
  SensorOptions sensor;
  TankOptions tank;
  /// As-built deviation of each face plate (with its marker) from the drawing:
  /// T_B_F_built = T_B_F * error, the error in F (m).
  std::map<vision::Face, Pose> target_build_error;

  /// Throws InputError "<context>: render.<field> ..." for a value out of range.
  void validate(const std::string& context) const;
};

/// At most this many co-moving lights.
constexpr int kMaxLights = 4;

/// Reads the `render:` section (a null node gives the defaults); strict.
RenderOptions read_render_options(const YAML::Node& node, const std::string& file);

}  // namespace camstick::render
