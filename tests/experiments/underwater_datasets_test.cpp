#include <gtest/gtest.h>

#include <cmath>

#include "experiments/experiment.h"

namespace camstick::experiments {
namespace {

TEST(UnderwaterDatasets, EveryImageGetsAPoseAndTheSmootherBeatsTheFilter) {
  ReproduceOptions options;
  options.scenario_dir = std::string(CAMSTICK_SOURCE_DIR) + "/scenarios";
  options.max_duration_s = 30.0;
  options.figures = false;
  options.progress = false;
  const ExperimentResult result = registered_experiments().at("U1").run(options);
  const auto& datasets = result.json.at("datasets");
  ASSERT_EQ(datasets.size(), 2u);
  for (const auto& row : datasets) {
    // Exposures at (i + 1/2) / 7.7 Hz up to half an interval before the end of 30 s:
    // i = 0 .. 230, so 231 images, none invalid.
    EXPECT_EQ(row.at("images").get<long>(), 231);
    EXPECT_EQ(row.at("invalid_images").get<long>(), 0);
    // The underwater scenarios have no IMU: the pose-only filter and its smoother.
    EXPECT_EQ(row.at("filter").get<std::string>(), "eskf");
    EXPECT_EQ(row.at("smoother").get<std::string>(), "rts-eskf");
    // A single controller's camera pose errs by 2.6 mm on average here (E4's closed
    // form); fusing both at 250 Hz must do far better, and smoothing better still.
    EXPECT_LT(row.at("causal_mean_mm").get<double>(), 0.5 * 2.63);
    EXPECT_LT(row.at("smoother_mean_mm").get<double>(), row.at("causal_mean_mm").get<double>());
    EXPECT_LT(row.at("smoother_mean_deg").get<double>(), row.at("causal_mean_deg").get<double>());
  }
}

}  // namespace
}  // namespace camstick::experiments
