// E6 on shortened scenarios: the offset's position error follows from the camera's
// speed, and the estimator recovers each injected offset.
#include <gtest/gtest.h>

#include "experiments/experiment.h"

namespace camstick::experiments {
namespace {

TEST(FusionSyncExperiment, OffsetErrorFollowsTheSpeedAndTheOffsetsAreRecovered) {
  ReproduceOptions o;
  o.scenario_dir = std::string(CAMSTICK_SOURCE_DIR) + "/scenarios";
  o.max_duration_s = 60.0;
  o.max_datasets = 1;
  o.figures = false;
  o.progress = false;
  const ExperimentResult r = registered_experiments().at("E6").run(o);
  EXPECT_DOUBLE_EQ(r.json["paper"]["position_error_mm"].get<double>(), 0.74);
  ASSERT_EQ(r.json["datasets"].size(), 1u);
  const auto& d = r.json["datasets"][0];
  const auto v = [&](const char* key) { return d[key].get<double>(); };
  // The paper's calculation: speed x offset = 56.8 mm/s x 13.0 ms = 0.738 mm for the stick
  // (the motion runs at 56.8 mm/s on its edges; corners slow the mean by under 1 %).
  EXPECT_NEAR(v("speed_times_offset_mm"), 0.738, 0.01);
  // Over 13 ms the camera moves on a straight line to within its curvature (radius
  // >= 0.1 m: a chord error below 1e-3 relative): displacement = mean speed x offset.
  EXPECT_NEAR(v("position_error_mm"), v("camera_speed_mm_s") * v("offset_ms") / 1000.0, 0.01 * v("position_error_mm"));
  // The offset adds its displacement to the fused error; correcting the stamps removes it
  // (to within the estimate's error of about 1 ms x 61 mm/s = 0.06 mm).
  EXPECT_GT(v("fused_with_offset_mm"), v("fused_no_offset_mm") + 0.5 * v("position_error_mm"));
  EXPECT_NEAR(v("fused_corrected_mm"), v("fused_no_offset_mm"), 0.1);
  // Each injected offset within 4 of its predicted standard errors.
  ASSERT_EQ(r.json["offset_estimation"].size(), 5u);
  for (const auto& e : r.json["offset_estimation"]) {
    EXPECT_LT(std::abs(e["error_ms"].get<double>()), 4.0 * e["predicted_std_ms"].get<double>()) << e.dump();
  }
}

}  // namespace
}  // namespace camstick::experiments
