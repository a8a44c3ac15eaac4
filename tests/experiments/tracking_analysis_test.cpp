#include "experiments/tracking_analysis.h"

#include <gtest/gtest.h>

#include <cmath>

namespace camstick::experiments {
namespace {

TEST(TrackingAnalysis, DistanceAndAngleStdMatchTheClosedForm) {
  ReproduceOptions options;
  options.scenario_dir = std::string(CAMSTICK_SOURCE_DIR) + "/scenarios";
  options.max_duration_s = 24.0;  // 6001 samples per dataset
  options.max_datasets = 2;
  options.figures = false;
  options.progress = false;
  const TrackingAnalysisResult run = run_tracking_analysis(options);
  ASSERT_EQ(run.datasets.size(), 2u);
  for (const TrackingAnalysisRow& row : run.datasets) {
    const double n = static_cast<double>(row.samples);
    EXPECT_EQ(n, 6001);
    // Closed form sqrt(2) x 1 mm and sqrt(2) x 0.1 deg; a sample std's standard error is
    // sigma / sqrt(2n) = 0.9 % here, so 5 % is over 5 standard errors (the bound).
    EXPECT_NEAR(row.distance_std_mm, std::sqrt(2.0), 0.05 * std::sqrt(2.0));
    EXPECT_NEAR(row.angle_std_deg, 0.1 * std::sqrt(2.0), 0.05 * 0.1 * std::sqrt(2.0));
    EXPECT_NEAR(row.distance_mean_mm, 526.0, 5.0 * std::sqrt(2.0) / std::sqrt(n));
    // The maximum deviation of n Gaussian draws: its spread is about 0.4 sigma.
    ASSERT_TRUE(row.predicted_distance_max_dev_mm.has_value());
    EXPECT_NEAR(row.distance_max_dev_mm, *row.predicted_distance_max_dev_mm, 4.0 * 0.4 * std::sqrt(2.0));
  }
  // The registered experiment is the report of that run.
  const ExperimentResult result = report_tracking_analysis(run);
  EXPECT_EQ(result.json, registered_experiments().at("E1").run(options).json);
  EXPECT_EQ(result.json.at("paper").at("distance_std_mm").get<double>(), 1.29);
  EXPECT_NE(result.markdown.find("fold"), std::string::npos);
}

}  // namespace
}  // namespace camstick::experiments
