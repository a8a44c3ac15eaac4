// `camstick evaluate` against `camstick reproduce`: on the same shortened simulated paper
// datasets, the evaluation of the written and re-loaded dataset gives E1's rigidity,
// E3's camera agreement and E5's optical-against-tracked numbers (and its errors against
// the truth). The experiments run here through the registry, as reproduce runs them.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "core/config/options_resolver.h"
#include "core/handeye/calibrate_dataset.h"
#include "core/handeye/combination.h"
#include "core/io/atomic_file.h"
#include "core/io/dataset.h"
#include "core/io/dataset_io.h"
#include "core/io/output_set.h"
#include "core/units.h"
#include "experiments/common.h"
#include "experiments/evaluate_recording.h"
#include "experiments/handeye_experiment.h"
#include "sim/simulator.h"
#include "tests/support/temp_dir.h"

namespace camstick::experiments {
namespace {

constexpr double kMm = units::kMmPerM;
constexpr double kDeg = units::kDegPerRad;

ReproduceOptions short_run() {
  ReproduceOptions o;
  o.scenario_dir = std::string(CAMSTICK_SOURCE_DIR) + "/scenarios";
  o.max_duration_s = 20.0;
  o.max_datasets = 1;
  o.figures = false;
  o.progress = false;
  return o;
}

/// Dataset 1 of the scenario under the options, written as a dataset directory and
/// loaded back, as `camstick simulate` then `camstick evaluate` would see it.
Dataset written_and_loaded(const ReproduceOptions& o, const std::string& scenario_file,
                           const std::filesystem::path& dir, sim::SimulatedDataset* simulated = nullptr) {
  const sim::Scenario s = load_scenario_for(o, scenario_file);
  const sim::SimulatedDataset d = sim::simulate(s, 1);
  sim::write_dataset(d, s, dir);
  if (simulated) *simulated = d;
  return io::load_dataset(dir);
}

RecordingEvaluation evaluate(const Dataset& dataset, const CalibrationFile& calibration) {
  return evaluate_recording(dataset, calibration, config::resolve_fusion_options({}, dataset).options,
                            config::resolve_calibration_options({}, dataset).options.samples, {});
}

// The files hold every pose to 17 significant digits and stamps to 1 ns; a stamp moved
// by < 1 ns moves an interpolated pose by < 1e-10 m at the stick's speeds, so the numbers
// agree to far better than 1e-6 mm / 1e-6 deg.
constexpr double kTolerance = 1e-6;

TEST(EvaluateRecording, GivesTheRigidityOfE1AndTheCameraAgreementOfE3) {
  const ReproduceOptions o = short_run();
  const nlohmann::json e1 = registered_experiments().at("E1").run(o).json.at("datasets").at(0);
  const nlohmann::json e3 = registered_experiments().at("E3").run(o).json.at("datasets").at(0);
  testing::TempDir dir;
  const Dataset square = written_and_loaded(o, "paper_square.yaml", dir.path() / "square");
  // E3 evaluates square dataset 1 with the calibration of paper_handeye dataset 1.
  ASSERT_EQ(e3.at("calibrated_on_paper_handeye_dataset").get<int>(), 1);
  const std::shared_ptr<const HandEyeTable> table = paper_handeye_table(o, 1);
  const handeye::HandEyeCalibration& c = *table->calibration;
  CalibrationFile calibration;
  calibration.T_H1_C = c.controllers[0].combined.T;
  calibration.T_H2_C = c.controllers[1].combined.T;
  const RecordingEvaluation r = evaluate(square, calibration);

  EXPECT_EQ(r.rigidity.distance_m.count, e1.at("samples").get<long>());
  EXPECT_NEAR(r.rigidity.distance_m.mean * kMm, e1.at("distance_mean_mm").get<double>(), kTolerance);
  EXPECT_NEAR(r.rigidity.distance_m.max_deviation * kMm, e1.at("distance_max_dev_mm").get<double>(), kTolerance);
  EXPECT_NEAR(r.rigidity.distance_m.std * kMm, e1.at("distance_std_mm").get<double>(), kTolerance);
  EXPECT_NEAR(r.rigidity.angle_rad.mean * kDeg, e1.at("angle_mean_deg").get<double>(), kTolerance);
  EXPECT_NEAR(r.rigidity.angle_rad.max_deviation * kDeg, e1.at("angle_max_dev_deg").get<double>(), kTolerance);
  EXPECT_NEAR(r.rigidity.angle_rad.std * kDeg, e1.at("angle_std_deg").get<double>(), kTolerance);

  EXPECT_EQ(r.agreement.translation.count, e3.at("stamps").get<long>());
  EXPECT_NEAR(r.agreement.translation.mean * kMm, e3.at("cams_mean_mm").get<double>(), kTolerance);
  EXPECT_NEAR(r.agreement.translation.max * kMm, e3.at("cams_max_mm").get<double>(), kTolerance);
  EXPECT_NEAR(r.agreement.translation.max_deviation * kMm, e3.at("cams_max_dev_mm").get<double>(), kTolerance);
  EXPECT_NEAR(r.agreement.translation.std * kMm, e3.at("cams_std_mm").get<double>(), kTolerance);
  EXPECT_NEAR(r.agreement.rotation.mean * kDeg, e3.at("cams_mean_deg").get<double>(), kTolerance);
  EXPECT_NEAR(r.agreement.rotation.std * kDeg, e3.at("cams_std_deg").get<double>(), kTolerance);
  EXPECT_FALSE(r.has_target_pose);  // paper_square has the target out of view
  EXPECT_TRUE(r.has_truth);
}

TEST(EvaluateRecording, GivesTheOpticalAgainstTrackedNumbersOfE5) {
  const ReproduceOptions o = short_run();
  const nlohmann::json e5 = registered_experiments().at("E5").run(o).json.at("datasets").at(0);
  testing::TempDir dir;
  sim::SimulatedDataset simulated;
  const Dataset dataset = written_and_loaded(o, "paper_handeye.yaml", dir.path() / "handeye", &simulated);
  const int calibrated_on = e5.at("calibrated_on_dataset").get<int>();
  const std::shared_ptr<const HandEyeTable> table = paper_handeye_table(o, calibrated_on);
  const handeye::HandEyeCalibration& c = *table->calibration;
  CalibrationFile calibration;
  calibration.T_H1_C = c.controllers[0].combined.T;
  calibration.T_H2_C = c.controllers[1].combined.T;
  // E5 estimates T_W_B from the chain of every sample; a calibration file carries the
  // T_W_B its calibration estimated. Hand evaluate the one E5 used.
  const handeye::SampleSet samples =
      handeye::build_samples(simulated.measured, config::resolve_calibration_options({}, dataset).options.samples);
  std::vector<Pose> chain;
  for (const handeye::HandEyeSample& s : samples.samples) {
    chain.push_back(s.T_W_H1 * calibration.T_H1_C * s.T_C_B);
    chain.push_back(s.T_W_H2 * calibration.T_H2_C * s.T_C_B);
  }
  calibration.T_W_B = handeye::combine_poses(chain).T;
  const RecordingEvaluation r = evaluate(dataset, calibration);

  ASSERT_TRUE(r.has_target_pose);
  EXPECT_EQ(r.target_pose_source, "calibration file");
  EXPECT_EQ(static_cast<long>(r.samples.samples.size()), e5.at("samples").get<long>());
  EXPECT_NEAR(r.optical_vs_camera[0].translation.mean * kMm, e5.at("optical_vs_camera1_mm").get<double>(), kTolerance);
  EXPECT_NEAR(r.optical_vs_camera[0].rotation.mean * kDeg, e5.at("optical_vs_camera1_deg").get<double>(), kTolerance);
  EXPECT_NEAR(r.optical_vs_camera[1].translation.mean * kMm, e5.at("optical_vs_camera2_mm").get<double>(), kTolerance);
  EXPECT_NEAR(r.optical_vs_camera[1].rotation.mean * kDeg, e5.at("optical_vs_camera2_deg").get<double>(), kTolerance);
  EXPECT_NEAR(r.optical_vs_camera[0].translation.rmse * kMm, e5.at("optical_vs_camera1_rms_mm").get<double>(),
              kTolerance);
  ASSERT_TRUE(r.has_truth);
  EXPECT_NEAR(r.truth_vs_optical.translation.mean * kMm, e5.at("optical_vs_truth_mm").get<double>(), kTolerance);
  EXPECT_NEAR(r.truth_vs_camera[0].translation.mean * kMm, e5.at("camera1_vs_truth_mm").get<double>(), kTolerance);
  EXPECT_NEAR(r.truth_vs_camera[1].rotation.mean * kDeg, e5.at("camera2_vs_truth_deg").get<double>(), kTolerance);
  // The fused column: every compared image has a valid fused pose, which lies nearer the
  // truth than either controller (it averages both).
  EXPECT_EQ(r.fused_invalid_at_images, 0);
  EXPECT_EQ(r.optical_vs_fused.translation.count, r.optical_vs_camera[0].translation.count);
  EXPECT_LT(r.truth_vs_fused.translation.mean,
            std::min(r.truth_vs_camera[0].translation.mean, r.truth_vs_camera[1].translation.mean));
  // Without a T_W_B in the file, evaluate estimates it from the chain as E5 does: the same
  // numbers (the same function on the same samples).
  calibration.T_W_B.reset();
  const RecordingEvaluation from_chain = evaluate(dataset, calibration);
  EXPECT_EQ(from_chain.target_pose_source, "chain");
  EXPECT_NEAR(from_chain.optical_vs_camera[1].translation.mean * kMm, e5.at("optical_vs_camera2_mm").get<double>(),
              kTolerance);
}

// The command writes its set: Markdown and JSON with the three tables, and the JSON holds
// the numbers of the evaluation.
TEST(EvaluateRecording, WritesMarkdownAndJsonAsOneSet) {
  const ReproduceOptions o = short_run();
  testing::TempDir dir;
  const Dataset square = written_and_loaded(o, "paper_square.yaml", dir.path() / "square");
  CalibrationFile calibration;
  calibration.T_H1_C = square.truth->T_H1_C;
  calibration.T_H2_C = square.truth->T_H2_C;
  calibration.T_W_B = square.truth->T_W_B;
  const RecordingEvaluation r = evaluate(square, calibration);
  const std::filesystem::path out = dir.path() / "evaluation";
  write_evaluation(out, r, false, "camstick evaluate (test)");
  write_evaluation(out, r, false, "camstick evaluate (test)");  // replaces the set
  EXPECT_TRUE(std::filesystem::exists(out / io::kManifestFile));
  const nlohmann::json j = nlohmann::json::parse(io::read_file(out / "evaluation.json"));
  EXPECT_NEAR(j.at("rigidity").at("distance").at("std_mm").get<double>(), r.rigidity.distance_m.std * kMm, 1e-9);
  EXPECT_NEAR(j.at("camera_agreement").at("translation").at("mean_mm").get<double>(),
              r.agreement.translation.mean * kMm, 1e-9);
  EXPECT_NEAR(j.at("optical_vs_fused").at("translation").at("mean_mm").get<double>(),
              r.optical_vs_fused.translation.mean * kMm, 1e-9);
  const std::string md = io::read_file(out / "evaluation.md");
  EXPECT_NE(md.find("Table 2"), std::string::npos);
  EXPECT_NE(md.find("Table 4"), std::string::npos);
  EXPECT_NE(md.find("Table 5"), std::string::npos);
  EXPECT_NE(md.find("Against the truth"), std::string::npos);
}

// The tracker error's correlation through `evaluate` (core/eval/error_correlation.h):
// white on the paper's noise (use eskf), correlated on the fitted vive-real tracker, with
// the fusion options eskf-gm needs in the report. 60 s of dataset 1: the estimate's
// relative standard error is about sqrt(10 tau / 60 s) = 40 %, so the test asks for the
// verdict and the order of magnitude: within a factor 4 of the fitted value, at least 3
// standard errors either side.
TEST(EvaluateRecording, SaysWhetherTheTrackerErrorIsCorrelatedAndWhatEskfGmNeeds) {
  ReproduceOptions o = short_run();
  o.max_duration_s = 60.0;
  testing::TempDir dir;
  for (const std::string file : {"paper_square.yaml", "vive_real_square.yaml"}) {
    const Dataset d = written_and_loaded(o, file, dir.path() / file);
    CalibrationFile calibration;
    calibration.T_H1_C = d.truth->T_H1_C;
    calibration.T_H2_C = d.truth->T_H2_C;
    const RecordingEvaluation r = evaluate(d, calibration);
    const std::string md = evaluation_markdown(r, {}, "camstick evaluate (test)");
    if (file == "paper_square.yaml") {
      EXPECT_EQ(r.tracker_error.correlation_time_s, 0.0);
      EXPECT_NE(md.find("Tracker error in time: white"), std::string::npos);
      continue;
    }
    const double tau =
        config::resolve_fusion_options({}, d).options.controller_noise.correlation_time_s;  // the fitted 0.954 s
    EXPECT_GT(r.tracker_error.correlation_time_s, tau / 4.0);
    EXPECT_LT(r.tracker_error.correlation_time_s, tau * 4.0);
    EXPECT_NE(md.find(fmt::format("correlation_time_s: {:.3f}", r.tracker_error.correlation_time_s)), std::string::npos)
        << md;
    EXPECT_NE(md.find("--filter eskf-gm"), std::string::npos);
  }
}

}  // namespace
}  // namespace camstick::experiments
