// E2R on one short dataset: every image is rendered and detected, the detected T_C_B is
// far closer to the truth than the oracle's 1 mm / 0.1 deg noise, and so is the optical
// camera pose of E5's chain.
#include <gtest/gtest.h>

#include "experiments/experiment.h"
#include "tests/support/temp_dir.h"

namespace camstick {
namespace {

TEST(VisionHandEyeRenderedExperiment, RenderedModeBesideOracleMode) {
  const testing::TempDir dir;
  experiments::ReproduceOptions options;
  options.scenario_dir = std::string(CAMSTICK_SOURCE_DIR) + "/scenarios";
  options.out_dir = dir.path();
  options.progress = false;
  options.figures = false;
  options.max_datasets = 1;
  options.max_duration_s = 10.0;
  const auto& entry = experiments::registered_experiments().at("E2R");
  const experiments::ExperimentResult r = entry.run(options);
  const auto& rows = r.json["datasets"];
  ASSERT_EQ(rows.size(), 1u);
  const auto& row = rows[0];
  EXPECT_EQ(row["detected"], row["images"]);
  // The oracle's error norm has mean 1.6 mm / 0.16 deg (1 mm, 0.1 deg per axis); the
  // detected poses are within a few tenths of a millimetre (V1 at 0.4-0.8 m).
  EXPECT_LT(row["target_in_camera_error_mean_mm"].get<double>(), 0.4);
  EXPECT_LT(row["target_in_camera_error_mean_deg"].get<double>(), 0.05);
  // The optical camera pose T_W_B T_C_B^-1 carries the T_C_B error through the 0.4-0.8 m
  // range: oracle mode about 2.5 mm, rendered mode several times less.
  EXPECT_LT(row["rendered_optical_vs_truth_mm"].get<double>(), 0.5 * row["oracle_optical_vs_truth_mm"].get<double>());
  for (const char* key :
       {"rendered_camera1_combined_mm", "rendered_camera2_combined_mm", "oracle_camera1_combined_mm"}) {
    EXPECT_TRUE(row.contains(key)) << key;
  }
  EXPECT_TRUE(r.json["paper"].contains("rendered_camera1_single_mm"));
}

}  // namespace
}  // namespace camstick
