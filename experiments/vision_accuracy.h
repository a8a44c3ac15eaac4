#pragma once
/// V1: the vision pipeline's own error against the truth. Images of the target are
/// rendered from known poses and the production pipeline (core/vision) measures T_C_B in
/// them: (a) over distance and viewing angle in clear water, (b) over the water's
/// turbidity (the paper's dyed water with its scattering scaled) under mixed sun and
/// co-moving light, the paper's reason for tracking from above the water. Errors:
/// translation norm (mm), rotation angle (deg), RMS distance of the detected corners from
/// the projection of the true ones (px), and the share of images with a pose.
#include <map>
#include <string>
#include <vector>

#include "core/geometry/types.h"
#include "experiments/common.h"
#include "experiments/experiment.h"
#include "render/fisheye_renderer.h"

namespace camstick::experiments {

struct VisionAccuracyConfig {
  std::vector<double> distances_m{0.3, 0.5, 0.8, 1.2};
  std::vector<double> view_angles_deg{0.0, 15.0, 30.0, 45.0};  ///< off the corner's diagonal
  int views_per_cell = 8;       ///< directions around the diagonal (fewer where outside the tank)
  std::vector<double> turbidity_distances_m{0.5, 1.0};
  std::vector<double> scattering_scales{0.0, 0.25, 0.5, 1.0, 2.0, 4.0};  ///< times the dyed preset's b
  int turbidity_views = 8;
  bool write_images = true;     ///< example images under out_dir/images/v1_*.png
};

/// V1's exposure: renders the probe view at exposure 1 and sets the renderer's exposure so
/// that the brightest 0.5 % of its pixels sit at 80 % of full scale, as a camera whose only
/// free parameter is its exposure time would. Returns the exposure (clamped to [0.05, 50]).
double auto_exposure(render::FisheyeRenderer& renderer, const Pose& probe_T_W_C);

/// One table cell of V1: its part ("distance_angle" in clear water, "turbidity" in the
/// dyed water with its scattering scaled), the water preset, the distance (m) and the
/// viewing angle (deg, part a) or the scattering scale with the resulting green
/// scattering and attenuation coefficients (1/m, part b), the exposure, the views rendered
/// and those with a pose, the views without one by reason, and over the views with a pose
/// the mean and max translation error (mm), rotation error (deg) and the mean corner RMS
/// (px).
struct VisionCell {
  int id = 0;  ///< from 1, over both parts
  std::string part, water;
  double distance_m = 0;
  double view_angle_deg = 0;  ///< part a
  double scattering_scale = 0, scattering_green_per_m = 0, attenuation_green_per_m = 0;  ///< part b
  double exposure = 0;
  long views = 0, detected = 0;
  std::map<std::string, long> skipped;  ///< views without a pose, by reason
  double translation_mean_mm = 0, translation_max_mm = 0, rotation_mean_deg = 0, rotation_max_deg = 0;
  double corner_rms_mean_px = 0;
};

/// What V1 measured: the facts of the clear-water scenario, the names of it and of the
/// turbid one, the three scenario files, the method (probe distance m, turbidity view
/// angle deg, the exposure's top fraction and target level, example width px, the
/// detector's minimum markers, the clear water's exposure), the cells of both parts in
/// order, and the example images written (relative to the output directory; none when
/// the config writes none).
struct VisionAccuracyResult {
  ScenarioFacts clear;
  std::string turbid_name;
  std::vector<std::string> scenario_files;
  double probe_distance_m = 0, turbidity_view_angle_deg = 0, exposure_top_fraction = 0, exposure_target_level = 0;
  int example_width_px = 0, min_markers = 0;
  double clear_exposure = 0;
  std::vector<VisionCell> cells;
  std::vector<std::string> figures;
};

/// Runs V1 with `config` (the run step). The registered experiment uses the defaults, or a
/// few cells of each table when the reproduce options shorten the runs (max_duration_s or
/// max_datasets set), so that quick looks and tests stay quick.
VisionAccuracyResult run_vision_accuracy(const ReproduceOptions& options, const VisionAccuracyConfig& config);

/// V1's JSON and Markdown from `result` alone.
ExperimentResult report_vision_accuracy(const VisionAccuracyResult& result);

}  // namespace camstick::experiments
