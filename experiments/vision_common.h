#pragma once
/// Rendered vision for the experiments: the images of a simulated dataset rendered in
/// memory from its true camera poses (render/) and the target detected in them
/// (core/vision), as `camstick render` then `camstick detect` would, without the PNGs.
#include <map>
#include <string>
#include <vector>

#include "core/eval/statistics.h"
#include "core/io/dataset.h"
#include "core/vision/target_detector.h"
#include "experiments/experiment.h"
#include "render/fisheye_renderer.h"
#include "sim/simulator.h"

namespace camstick::experiments {

struct RenderedVision {
  Dataset measured;  ///< the dataset's measurements with target_in_camera from the images
  long images = 0, detected = 0;
  std::map<std::string, long> skipped;  ///< images without a pose, by reason
  std::vector<double> error_m, error_rad;  ///< detected T_C_B against the truth, per detected image
  std::vector<double> corner_rms_px;       ///< detected corners against the true corners' projection
};

/// Renders and detects every image of `dataset` (simulated from `scenario`, whose
/// `target:` and `render:` sections describe the scene). The sensor-noise pattern of
/// image i is seeded by (dataset seed, "render.noise", i), as in `camstick render`.
/// Throws InputError when the target is in view in none of the images.
RenderedVision render_and_detect(const sim::SimulatedDataset& dataset, const sim::Scenario& scenario,
                                 const vision::TargetDetectorOptions& detector_options,
                                 const ReproduceOptions& options, const std::string& experiment_id);

/// The markers of a frame that its board pose used (outliers and edge-on markers left out).
std::vector<vision::MarkerObservation> used_markers(const vision::FrameDetection& frame);

/// Detector options for a render scene: the edge refinement reads sRGB pixels when the
/// renderer writes them.
vision::TargetDetectorOptions detector_options_for(const render::RenderScene& scene);

}  // namespace camstick::experiments
