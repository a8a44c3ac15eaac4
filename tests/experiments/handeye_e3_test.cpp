// E3 on one shortened square dataset: keys, the paper's values, and the tracker-noise
// floor against its closed form.
#include <gtest/gtest.h>

#include <cmath>

#include "experiments/experiment.h"

namespace camstick::experiments {
namespace {

TEST(HandEyeE3, MeasuresTheTwoCameraPosesAgainstTheTrackerFloor) {
  ReproduceOptions options;
  options.scenario_dir = std::string(CAMSTICK_SOURCE_DIR) + "/scenarios";
  options.max_duration_s = 20.0;  // 5001 tracking stamps; the calibration: 154 images, 3 sets of 50
  options.max_datasets = 1;
  options.figures = false;
  options.progress = false;
  const ExperimentResult result = registered_experiments().at("E3").run(options);
  const auto& row = result.json.at("datasets").at(0);
  EXPECT_EQ(row.at("stamps").get<long>(), 5001);
  for (const char* key : {"cams_mean_mm", "cams_max_mm", "cams_std_mm", "cams_mean_deg", "cams_max_deg",
                          "cams_std_deg", "cams_max_dev_mm", "cams_max_dev_deg"}) {
    ASSERT_TRUE(row.contains(key)) << key;
    EXPECT_GT(row.at(key).get<double>(), 0.0) << key;
  }
  EXPECT_LT(row.at("cams_mean_mm").get<double>(), row.at("cams_max_mm").get<double>());
  // With the true X the RMS of |t| and of the angle is the first-order closed form. The
  // RMS of n = 5001 draws has a relative standard error of about
  // sqrt(Var(|t|^2)) / (2 E|t|^2) / sqrt(n) <= sqrt(2) / 2 / sqrt(n) = 1 %; 3 % is 3 of them.
  EXPECT_NEAR(row.at("cams_truth_rms_mm").get<double>(), row.at("predicted_truth_rms_mm").get<double>(),
              0.03 * row.at("predicted_truth_rms_mm").get<double>());
  EXPECT_NEAR(row.at("cams_truth_rms_deg").get<double>(), row.at("predicted_truth_rms_deg").get<double>(),
              0.03 * row.at("predicted_truth_rms_deg").get<double>());
  EXPECT_DOUBLE_EQ(result.json.at("paper").at("cams_mean_mm").get<double>(), 3.53);
  EXPECT_DOUBLE_EQ(result.json.at("paper").at("cams_mean_deg").get<double>(), 0.21);
  EXPECT_EQ(result.json.at("paper_real").size(), 5u);
  EXPECT_DOUBLE_EQ(result.json.at("paper_real").at(1).at("cams_max_dev_mm").get<double>(), 14.42);
}

}  // namespace
}  // namespace camstick::experiments
