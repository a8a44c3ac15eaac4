// V1 on a few views: the pipeline meets the bound in clear water at 0.5 m, and
// turbidity costs detections.
#include <gtest/gtest.h>

#include "experiments/vision_accuracy.h"
#include "tests/support/temp_dir.h"

namespace camstick {
namespace {

TEST(VisionAccuracyExperiment, ClearWaterMeetsTheBoundAndTurbidityCostsDetections) {
  const testing::TempDir dir;
  experiments::ReproduceOptions options;
  options.scenario_dir = std::string(CAMSTICK_SOURCE_DIR) + "/scenarios";
  options.out_dir = dir.path();
  options.progress = false;
  experiments::VisionAccuracyConfig config;
  config.distances_m = {0.5};
  config.view_angles_deg = {0.0};
  config.views_per_cell = 3;
  config.turbidity_distances_m = {0.5};
  config.scattering_scales = {1.0, 8.0};
  config.turbidity_views = 3;
  config.write_images = false;
  const experiments::ExperimentResult r =
      experiments::report_vision_accuracy(experiments::run_vision_accuracy(options, config));
  const auto& rows = r.json["datasets"];
  ASSERT_EQ(rows.size(), 3u);
  const auto& clear = rows[0];
  EXPECT_EQ(clear["part"], "distance_angle");
  EXPECT_EQ(clear["detected"], 3);
  EXPECT_LT(clear["translation_max_mm"].get<double>(), 1.0);
  EXPECT_LT(clear["rotation_max_deg"].get<double>(), 0.1);
  EXPECT_LT(clear["corner_rms_mean_px"].get<double>(), 0.1);
  // The paper's dyed water still shows the target at 0.5 m; eight times its scattering
  // (c about 6 per metre in green: the light loses e^-6 on the way there and back) hides it.
  EXPECT_EQ(rows[1]["detected"], 3);
  EXPECT_LT(rows[2]["detection_rate"].get<double>(), rows[1]["detection_rate"].get<double>());
  EXPECT_NE(r.markdown.find("(b) Over turbidity"), std::string::npos);
}

}  // namespace
}  // namespace camstick
