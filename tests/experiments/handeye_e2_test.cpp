// E2 on one shortened paper_handeye dataset: the keys of paper_sim.json, the paper's
// values, and our reading of the paper's columns checked against an independent
// computation over the true trajectories.
#include <gtest/gtest.h>

#include <cmath>

#include "core/geometry/pose_ops.h"
#include "experiments/common.h"
#include "experiments/handeye_experiment.h"
#include "sim/simulator.h"

namespace camstick::experiments {
namespace {

ReproduceOptions short_run() {
  ReproduceOptions options;
  options.scenario_dir = std::string(CAMSTICK_SOURCE_DIR) + "/scenarios";
  options.max_duration_s = 40.0;  // 308 images: 6 sets of 50
  options.max_datasets = 1;
  options.figures = false;
  options.progress = false;
  return options;
}

TEST(HandEyeE2, WritesEveryQuantityAndThePapersTable) {
  const ExperimentResult result = registered_experiments().at("E2").run(short_run());
  const auto& row = result.json.at("datasets").at(0);
  EXPECT_EQ(row.at("id").get<int>(), 1);
  EXPECT_EQ(row.at("sets").get<int>(), 6);
  for (const char* stem : {"handeye", "camera1", "camera2"}) {
    for (const char* kind : {"single", "combined", "joint"}) {
      for (const char* unit : {"mm", "deg"}) {
        const std::string key = std::string(stem) + "_" + kind + "_" + unit;
        ASSERT_TRUE(row.contains(key)) << key;
        EXPECT_TRUE(std::isfinite(row.at(key).get<double>())) << key;
        EXPECT_GT(row.at(key).get<double>(), 0.0) << key;
      }
    }
  }
  // The paper's means over its five datasets (Table 4).
  const auto& paper = result.json.at("paper");
  EXPECT_NEAR(paper.at("handeye_single_mm").get<double>(), (1.88 + 2.03 + 2.09 + 2.20 + 1.92) / 5, 1e-12);
  EXPECT_NEAR(paper.at("camera2_combined_deg").get<double>(), (0.01 + 0.02 + 0.04 + 0.03 + 0.03) / 5, 1e-12);
  EXPECT_EQ(result.json.at("paper_datasets").size(), 5u);
  EXPECT_NE(result.markdown.find("| 1 | 1.88 | 0.36 | 2.23 | 0.25 | 2.33 | 0.14 |"), std::string::npos);
}

// epsilon_C is the camera pose through the true controller pose against the true camera
// pose, averaged over the calibrations; epsilon_TF the transform between the two camera
// poses. Computed here over every true tracking stamp, they must equal E2's numbers
// (which use the identities camera error = X error and T_C1_C2 = X_1^-1 T_H1_H2 X_2) to
// rounding.
TEST(HandEyeE2, ColumnsAreTheCameraPoseErrorsOverTheTrueTrajectory) {
  const ReproduceOptions options = short_run();
  const std::shared_ptr<const HandEyeTable> shared = paper_handeye_table(options, 1);
  const HandEyeTable& table = *shared;
  const sim::SimulatedDataset d = sim::simulate(load_scenario_for(options, "paper_handeye.yaml"), 1);
  const auto& singles_1 = table.calibration->controllers[0].singles;
  const auto& singles_2 = table.calibration->controllers[1].singles;
  double camera1_m = 0, camera2_rad = 0, tf_m = 0, tf_rad = 0;
  for (size_t k = 0; k < singles_1.size(); ++k) {
    for (size_t i = 0; i < d.truth_camera.size(); i += 97) {  // every 97th stamp: 103 poses
      const Pose T_W_C1 = d.truth_controller_1[i].pose * singles_1[k];
      const Pose T_W_C2 = d.truth_controller_2[i].pose * singles_2[k];
      const double w = 1.0 / (static_cast<double>(singles_1.size()) * std::ceil(d.truth_camera.size() / 97.0));
      camera1_m += w * pose_error(d.truth_camera[i].pose, T_W_C1).translation_m;
      camera2_rad += w * pose_error(d.truth_camera[i].pose, T_W_C2).rotation_rad;
      const PoseError tf = pose_error(Pose::Identity(), T_W_C1.inverse() * T_W_C2);
      tf_m += w * tf.translation_m;
      tf_rad += w * tf.rotation_rad;
    }
  }
  EXPECT_NEAR(camera1_m, table.camera_single_m[0], 1e-9);
  EXPECT_NEAR(camera2_rad, table.camera_single_rad[1], 1e-9);
  EXPECT_NEAR(tf_m, table.handeye_single_m, 1e-9);
  EXPECT_NEAR(tf_rad, table.handeye_single_rad, 1e-9);
}

}  // namespace
}  // namespace camstick::experiments
