// `camstick refine` as a user runs it on short simulated datasets of the E10 scenario: the
// file it writes (the calibration schema, read by `fuse`), its exit codes and one-line
// errors (no target views, a calibration without covariances, a file it did not write).
#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/geometry/pose_ops.h"
#include "core/geometry/se3.h"
#include "core/io/atomic_file.h"
#include "core/io/calibration_file.h"
#include "sim/simulator.h"
#include "tests/support/run_camstick.h"
#include "tests/support/scenario_text.h"
#include "tests/support/temp_dir.h"

namespace camstick {
namespace {

using ::testing::HasSubstr;
using testing::replaced;
using ::testing::StartsWith;

/// vive_real_refine.yaml shortened to 20 s with the calibration motion's rotations, and
/// `from` replaced by `to`, simulated into DIR/name.
std::filesystem::path dataset(const testing::TempDir& dir, const std::string& name, const std::string& from = "",
                              const std::string& to = "") {
  std::string text = testing::scenario_text("vive_real_refine.yaml");
  text = replaced(text, "durations_s: [112, 124, 131, 138, 119]", "durations_s: [20]");
  text = replaced(text, "rotation_amplitude_deg: [5.0, 5.0, 10.0]", "rotation_amplitude_deg: [20.0, 20.0, 20.0]");
  if (!from.empty()) text = replaced(text, from, to);
  const auto file = dir.path() / (name + ".yaml");
  io::write_file_atomically(file, text);
  const sim::Scenario scenario = sim::load_scenario(file.string());
  sim::write_dataset(sim::simulate(scenario, 1), scenario, dir.path() / name);
  return dir.path() / name;
}

/// The dataset's true calibration moved by 4 mm / 0.15 deg, with covariances (or without).
std::filesystem::path perturbed_calibration(const std::filesystem::path& dataset, const std::filesystem::path& out,
                                            bool with_covariances) {
  const CalibrationFile truth = io::read_calibration(dataset / "truth/handeye.yaml");
  Vector6d d1, d2;
  d1 << 0.0032, -0.0024, 0.0, 0.0, 0.0016, 0.0021;
  d2 << 0.0, 0.0, 0.004, 0.0026, 0.0, 0.0;
  CalibrationFile c;
  c.T_H1_C = truth.T_H1_C * se3::exp(d1);
  c.T_H2_C = truth.T_H2_C * se3::exp(d2);
  if (with_covariances) {
    Vector6d v;
    v << Eigen::Vector3d::Constant(0.0023 * 0.0023), Eigen::Vector3d::Constant(0.0015 * 0.0015);
    c.covariance_H1_C = c.covariance_H2_C = Matrix6d(v.asDiagonal());
  }
  c.method = "perturbed truth (test)";
  io::write_calibration(out, c);
  return out;
}

TEST(RefineCommand, WritesARefinedCalibrationThatFuseReads) {
  const testing::TempDir dir;
  const auto data = dataset(dir, "short");
  const auto start = perturbed_calibration(data, dir.path() / "start.yaml", true);
  const auto out = dir.path() / "refined.yaml";
  const testing::CommandRun run =
      testing::run_camstick({"refine", data.string(), "--calib", start.string(), "--out", out.string()});
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_THAT(run.output, HasSubstr("left out: "));
  EXPECT_THAT(run.output, HasSubstr("target_not_detected"));
  EXPECT_THAT(run.output, HasSubstr("camera time offset: "));
  EXPECT_THAT(run.output, HasSubstr("against the dataset's truth"));
  EXPECT_THAT(io::read_file(out), StartsWith("# written by camstick refine"));
  const CalibrationFile refined = io::read_calibration(out);
  ASSERT_TRUE(refined.T_W_B && refined.covariance_H1_C && refined.covariance_H2_C && refined.covariance_W_B);
  ASSERT_TRUE(refined.camera_time_offset_s && refined.camera_time_offset_variance_s2);
  EXPECT_GT(*refined.camera_time_offset_variance_s2, 0.0);
  EXPECT_THAT(refined.method, HasSubstr("refine: batch least squares over"));
  EXPECT_GT(refined.rejection_reasons.at("target_not_detected"), 0);
  // A second run replaces the file it wrote; fuse takes it as its calibration.
  EXPECT_EQ(
      testing::run_camstick({"refine", data.string(), "--calib", start.string(), "--out", out.string()}).exit_code, 0);
  const testing::CommandRun fuse = testing::run_camstick({"fuse", data.string(), "--calib", out.string(), "--filter",
                                                          "eskf-gm", "--out", (dir.path() / "fused").string()});
  EXPECT_EQ(fuse.exit_code, 0) << fuse.output;
  EXPECT_THAT(fuse.output, HasSubstr("camera time offset: "));
  // The ground truth per image keeps the images' own stamps (fused at stamp - offset).
  const std::string images = io::read_file(data / "images/images.csv");
  const std::string first_image_stamp =
      images.substr(images.find('\n') + 1, images.find(',', images.find('\n')) - images.find('\n') - 1);
  const std::string csv = io::read_file(dir.path() / "fused/groundtruth_per_image.csv");
  EXPECT_EQ(csv.substr(csv.find('\n') + 1, first_image_stamp.size()), first_image_stamp);
}

TEST(RefineCommand, ARecordingWithoutTargetViewsIsNothingToRefineFrom) {
  const testing::TempDir dir;
  const auto data =
      dataset(dir, "blind", "vision:\n  profile: oracle\n  translation_sigma_m: 0.001\n  rotation_sigma_deg: 0.1",
              "vision:\n  profile: none");
  const auto start = perturbed_calibration(data, dir.path() / "start.yaml", true);
  const testing::CommandRun run = testing::run_camstick(
      {"refine", data.string(), "--calib", start.string(), "--out", (dir.path() / "refined.yaml").string()});
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_THAT(run.output, HasSubstr("the target is seen in none of its 154 images"));
  EXPECT_THAT(run.output, HasSubstr("nothing to refine from"));
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "refined.yaml"));
}

TEST(RefineCommand, ACalibrationWithoutCovariancesNeedsPriorSigmas) {
  const testing::TempDir dir;
  const auto data = dataset(dir, "short");
  const auto start = perturbed_calibration(data, dir.path() / "start.yaml", false);
  const auto out = dir.path() / "refined.yaml";
  const testing::CommandRun refused =
      testing::run_camstick({"refine", data.string(), "--calib", start.string(), "--out", out.string()});
  EXPECT_EQ(refused.exit_code, 2) << refused.output;
  EXPECT_THAT(refused.output, HasSubstr("start.yaml: no covariance_H1_C"));
  EXPECT_THAT(refused.output, HasSubstr("--prior-sigma-mm and --prior-sigma-deg"));
  const testing::CommandRun given =
      testing::run_camstick({"refine", data.string(), "--calib", start.string(), "--out", out.string(),
                             "--prior-sigma-mm", "2.3", "--prior-sigma-deg", "0.09"});
  EXPECT_EQ(given.exit_code, 0) << given.output;
}

TEST(RefineCommand, NeverReplacesAFileItDidNotWrite) {
  const testing::TempDir dir;
  const auto data = dataset(dir, "short");
  const auto start = perturbed_calibration(data, dir.path() / "start.yaml", true);
  const auto foreign = dir.path() / "notes.yaml";
  io::write_file_atomically(foreign, "mine: true\n");
  const testing::CommandRun run =
      testing::run_camstick({"refine", data.string(), "--calib", start.string(), "--out", foreign.string()});
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_EQ(io::read_file(foreign), "mine: true\n");
  const testing::CommandRun onto_input =
      testing::run_camstick({"refine", data.string(), "--calib", start.string(), "--out", start.string()});
  EXPECT_EQ(onto_input.exit_code, 2) << onto_input.output;
}

}  // namespace
}  // namespace camstick
