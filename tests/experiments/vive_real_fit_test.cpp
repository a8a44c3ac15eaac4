// The vive-real profile of scenarios/vive_real_square.yaml against the paper's real
// tables: the five statistics E9 fits come out within +-20 % of the paper's real means
// (the acceptance band), and the simulator draws the very samples the fit's
// model draws (so the fit and `camstick simulate` agree).
#include "experiments/vive_real_fit.h"

#include <gtest/gtest.h>

#include "core/io/yaml_map.h"
#include "experiments/paper_values.h"
#include "sim/scenario.h"
#include "sim/simulator.h"

namespace camstick::experiments {
namespace {

sim::CorrelatedPoseNoise scenario_noise(const sim::Scenario& s) {
  io::YamlMap m(s.tracker_noise.params, s.tracker_noise.file, s.tracker_noise.prefix);
  return sim::read_correlated_noise(m);
}

TEST(ViveRealFit, TheScenariosTrackerIsWithinTwentyPercentOfThePapersRealTables) {
  const std::string dir = std::string(CAMSTICK_SOURCE_DIR) + "/scenarios/";
  const sim::Scenario square = sim::load_scenario(dir + "paper_square.yaml");
  const sim::Scenario fitted = sim::load_scenario(dir + "vive_real_square.yaml");
  const ViveRealStatistics s = vive_real_statistics(square, scenario_noise(fitted));
  const double targets[5] = {paper::mean_of(paper::kRealTracking, &paper::TrackingRow::std_mm),
                             paper::mean_of(paper::kRealTracking, &paper::TrackingRow::max_dev_mm),
                             paper::mean_of(paper::kRealTracking, &paper::TrackingRow::std_deg),
                             paper::kRealCamerasMeanMm, paper::kRealCamerasMeanDeg};
  for (int i = 0; i < 5; ++i) {
    EXPECT_NEAR(s.values[i], targets[i], 0.2 * targets[i]) << ViveRealStatistics::kKeys[i];
  }
}

TEST(ViveRealFit, TheSimulatorDrawsTheFitsSamples) {
  const std::string dir = std::string(CAMSTICK_SOURCE_DIR) + "/scenarios/";
  sim::Scenario fitted = sim::load_scenario(dir + "vive_real_square.yaml");
  fitted.dataset_count = 1;
  fitted.durations_s = {4.0};
  const sim::SimulatedDataset d = sim::simulate(fitted, 1);
  const auto model = sim::make_correlated_noise(scenario_noise(fitted));
  sim::NoiseStreams streams(d.seed, 1);
  ASSERT_EQ(d.measured.controller_1.size(), d.truth_controller_1.size());
  for (size_t k = 0; k < d.truth_controller_1.size(); ++k) {
    const StampedPose& truth = d.truth_controller_1[k];
    const Pose expected = model->measure({truth.t_s, 1, truth.pose, std::nullopt, true}, streams)->T_W_H;
    EXPECT_TRUE(expected.isApprox(d.measured.controller_1[k].pose, 1e-12)) << k;
  }
}

}  // namespace
}  // namespace camstick::experiments
