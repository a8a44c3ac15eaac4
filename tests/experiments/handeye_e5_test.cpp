// E5 on two shortened paper_handeye datasets, each evaluated with the other's
// calibration: keys, the paper's real table, and optical vs tracked against the noise
// model's prediction.
#include <gtest/gtest.h>

#include "experiments/experiment.h"

namespace camstick::experiments {
namespace {

TEST(HandEyeE5, OpticalAgainstTrackedMatchesTheNoiseModel) {
  ReproduceOptions options;
  options.scenario_dir = std::string(CAMSTICK_SOURCE_DIR) + "/scenarios";
  options.max_duration_s = 60.0;  // 462 images per dataset, 9 sets of 50
  options.max_datasets = 2;
  options.figures = false;
  options.progress = false;
  const ExperimentResult result = registered_experiments().at("E5").run(options);
  const auto& datasets = result.json.at("datasets");
  ASSERT_EQ(datasets.size(), 2u);
  EXPECT_EQ(datasets.at(0).at("calibrated_on_dataset").get<int>(), 2);
  EXPECT_EQ(datasets.at(1).at("calibrated_on_dataset").get<int>(), 1);
  for (const auto& row : datasets) {
    EXPECT_EQ(row.at("samples").get<long>(), 462);
    // The RMS over n = 462 images has a relative standard error of at most
    // sqrt(2) / 2 / sqrt(n) = 3.3 %; the calibration's own error (a few tenths of a mm)
    // adds in quadrature to the 3.4 mm, below 1 %. 12 % is more than 3 standard errors.
    for (const char* k : {"1", "2"}) {
      const double measured = row.at(std::string("optical_vs_camera") + k + "_rms_mm").get<double>();
      const double predicted = row.at(std::string("predicted_optical_vs_camera") + k + "_rms_mm").get<double>();
      EXPECT_NEAR(measured, predicted, 0.12 * predicted) << "camera " << k;
    }
    // T_W_B from 2 x 462 chain poses: their ~3.4 mm RMS noise averages to 0.11 mm; what
    // remains is the calibration's error, which enters every chain pose alike. One
    // single of 50 samples is off by about 1.4 mm (E2), the combination of 9 by
    // 1.4 / 3 = 0.47 mm in the mean; a 3-D error norm exceeds 2.1 times its mean with
    // probability about 1 %, hence 1 mm.
    EXPECT_LT(row.at("target_chain_mm").get<double>(), 1.0);
  }
  EXPECT_TRUE(result.json.at("paper").empty());
  EXPECT_DOUBLE_EQ(result.json.at("paper_real").at(0).at("optical_vs_camera2_mm").get<double>(), 5.49);
}

}  // namespace
}  // namespace camstick::experiments
