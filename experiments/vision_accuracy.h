#pragma once
/// V1: the vision pipeline's own error against the truth. Images of the target are
/// rendered from known poses and the production pipeline (core/vision) measures T_C_B in
/// them: (a) over distance and viewing angle in clear water, (b) over the water's
/// turbidity (the paper's dyed water with its scattering scaled) under mixed sun and
/// co-moving light, the paper's reason for tracking from above the water. Errors:
/// translation norm (mm), rotation angle (deg), RMS distance of the detected corners from
/// the projection of the true ones (px), and the share of images with a pose.
#include <vector>

#include "core/geometry/types.h"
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

/// Runs V1 with `config`. The registered experiment uses the defaults, or a few cells of
/// each table when the reproduce options shorten the runs (max_duration_s or
/// max_datasets set), so that quick looks and tests stay quick.
/// V1's exposure: renders the probe view at exposure 1 and sets the renderer's exposure so
/// that the brightest 0.5 % of its pixels sit at 80 % of full scale, as a camera whose only
/// free parameter is its exposure time would. Returns the exposure (clamped to [0.05, 50]).
double auto_exposure(render::FisheyeRenderer& renderer, const Pose& probe_T_W_C);

ExperimentResult run_vision_accuracy(const ReproduceOptions& options, const VisionAccuracyConfig& config);

}  // namespace camstick::experiments
