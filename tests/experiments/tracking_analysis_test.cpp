#include <gtest/gtest.h>

#include <cmath>

#include "experiments/experiment.h"

namespace camstick::experiments {
namespace {

TEST(TrackingAnalysis, DistanceAndAngleStdMatchTheClosedForm) {
  ReproduceOptions options;
  options.scenario_dir = std::string(CAMSTICK_SOURCE_DIR) + "/scenarios";
  options.max_duration_s = 24.0;  // 6001 samples per dataset
  options.max_datasets = 2;
  options.figures = false;
  options.progress = false;
  const ExperimentResult result = registered_experiments().at("E1").run(options);
  const auto& datasets = result.json.at("datasets");
  ASSERT_EQ(datasets.size(), 2u);
  for (const auto& row : datasets) {
    const double n = row.at("samples").get<double>();
    EXPECT_EQ(n, 6001);
    // Closed form sqrt(2) x 1 mm and sqrt(2) x 0.1 deg; a sample std's standard error is
    // sigma / sqrt(2n) = 0.9 % here, so 5 % is over 5 standard errors (the bound).
    EXPECT_NEAR(row.at("distance_std_mm").get<double>(), std::sqrt(2.0), 0.05 * std::sqrt(2.0));
    EXPECT_NEAR(row.at("angle_std_deg").get<double>(), 0.1 * std::sqrt(2.0), 0.05 * 0.1 * std::sqrt(2.0));
    EXPECT_NEAR(row.at("distance_mean_mm").get<double>(), 526.0, 5.0 * std::sqrt(2.0) / std::sqrt(n));
    // The maximum deviation of n Gaussian draws: its spread is about 0.4 sigma.
    EXPECT_NEAR(row.at("distance_max_dev_mm").get<double>(), row.at("predicted_distance_max_dev_mm").get<double>(),
                4.0 * 0.4 * std::sqrt(2.0));
  }
  EXPECT_EQ(result.json.at("paper").at("distance_std_mm").get<double>(), 1.29);
  EXPECT_NE(result.markdown.find("fold"), std::string::npos);
}

}  // namespace
}  // namespace camstick::experiments
