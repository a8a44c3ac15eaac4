// `camstick calibrate` end to end on short simulated datasets: the library call and the
// program (exit codes, one-line errors, the file it writes).
#include "core/handeye/calibrate_dataset.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fmt/format.h>
#include <sys/wait.h>
#include "tests/support/run_camstick.h"

#include <array>
#include <cstdio>

#include "core/config/options_resolver.h"
#include "core/geometry/se3.h"
#include "core/io/atomic_file.h"
#include "core/io/calibration_file.h"
#include "core/io/dataset_io.h"
#include "sim/simulator.h"
#include "tests/support/scenario_text.h"
#include "tests/support/temp_dir.h"

namespace camstick::handeye {
namespace {

using ::testing::HasSubstr;

using testing::CommandRun;

CommandRun run(const std::string& arguments) { return testing::run_camstick(arguments); }

/// paper_handeye.yaml shortened to `duration` s (7.7 images per s), written as a dataset.
std::filesystem::path simulated_dataset(const camstick::testing::TempDir& dir, const std::string& scenario_text,
                                        const std::string& name) {
  const auto scenario_path = dir.path() / (name + ".yaml");
  io::write_file_atomically(scenario_path, scenario_text);
  const sim::Scenario scenario = sim::load_scenario(scenario_path.string());
  const auto dataset_dir = dir.path() / name;
  sim::write_dataset(sim::simulate(scenario, 1), scenario, dataset_dir);
  return dataset_dir;
}

std::string short_handeye(double duration_s) {
  return camstick::testing::replaced(camstick::testing::scenario_text("paper_handeye.yaml"), "durations_s: [140]",
                                     fmt::format("durations_s: [{}]", duration_s));
}

// 30 s give 231 images: the scenario's 20 disjoint sets of 50 cannot be formed, so the
// sets are drawn at random, overlapping, and the summary says so; with --sets 4 they are
// disjoint again, and every component of
// the joint result lies within 5 sigma of the truth (a false alarm for one of 18
// Gaussian components has probability 18 x 5.7e-7 = 1e-5).
TEST(CalibrateCommand, CalibratesAShortDataset) {
  const camstick::testing::TempDir dir;
  const auto dataset = simulated_dataset(dir, short_handeye(30), "short");
  const auto out = dir.path() / "handeye.yaml";
  const CommandRun overlapping = run("calibrate " + dataset.string() + " --out " + out.string());
  ASSERT_EQ(overlapping.exit_code, 0) << overlapping.output;
  EXPECT_THAT(overlapping.output, HasSubstr("method: park, 20 sets of 50 (overlapping random sets: only 231 samples)"));
  EXPECT_THAT(io::read_file(out), HasSubstr("selection: overlapping_random"));

  const CommandRun ok = run("calibrate " + dataset.string() + " --out " + out.string() + " --sets 4");
  ASSERT_EQ(ok.exit_code, 0) << ok.output;
  EXPECT_THAT(ok.output, HasSubstr("method: park, 4 sets of 50 (interleaved)"));
  EXPECT_THAT(ok.output, HasSubstr("samples: 231 used, 0 rejected"));
  EXPECT_THAT(ok.output, HasSubstr("camera poses through controller 1 vs 2"));
  EXPECT_THAT(ok.output, HasSubstr("against the dataset's truth"));

  const CalibrationFile file = io::read_calibration(out);
  const Dataset loaded = io::load_dataset(dataset);
  ASSERT_TRUE(loaded.truth && file.T_W_B && file.covariance_H1_C && file.covariance_H2_C);
  EXPECT_EQ(file.samples_used, 231);
  const DatasetCalibration direct = calibrate_dataset(loaded, [&] {
    CalibrationOptions o = config::resolve_calibration_options({}, loaded).options;
    o.set_count = 4;
    return o;
  }());
  ASSERT_TRUE(direct.calibration.joint);
  EXPECT_TRUE(file.T_H1_C.isApprox(direct.calibration.X(1), 1e-12));
  const auto within_5_sigma = [](const Pose& truth, const Pose& estimate, const Matrix6d& covariance) {
    const Vector6d e = se3::log(truth.inverse() * estimate);
    for (int i = 0; i < 6; ++i) EXPECT_LT(std::abs(e(i)), 5.0 * std::sqrt(covariance(i, i))) << "component " << i;
  };
  within_5_sigma(loaded.truth->T_H1_C, file.T_H1_C, *file.covariance_H1_C);
  within_5_sigma(loaded.truth->T_H2_C, file.T_H2_C, *file.covariance_H2_C);
  within_5_sigma(loaded.truth->T_W_B, *file.T_W_B, direct.calibration.joint->covariance_W_B());
}

TEST(CalibrateCommand, PureTranslationExitsTwoSayingWhatMotionIsMissing) {
  const camstick::testing::TempDir dir;
  std::string text = short_handeye(30);
  for (const char* key : {"azimuth_amplitude_deg: 20.0", "elevation_amplitude_deg: 20.0", "roll_amplitude_deg: 20.0"}) {
    text = camstick::testing::replaced(text, key, std::string(key).substr(0, std::string(key).find(':')) + ": 0.0");
  }
  const auto dataset = simulated_dataset(dir, text, "translation");
  const CommandRun r =
      run("calibrate " + dataset.string() + " --out " + (dir.path() / "x.yaml").string() + " --sets 4");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.output, HasSubstr("set 1 of 4, controller 1: the motion is a pure translation"));
  EXPECT_THAT(r.output, HasSubstr("rotate the camera about at least two non-parallel axes"));
}

TEST(CalibrateCommand, RollOnlyExitsTwoNamingTheSingleAxis) {
  const camstick::testing::TempDir dir;
  std::string text = short_handeye(30);
  text = camstick::testing::replaced(text, "azimuth_amplitude_deg: 20.0", "azimuth_amplitude_deg: 0.0");
  text = camstick::testing::replaced(text, "elevation_amplitude_deg: 20.0", "elevation_amplitude_deg: 0.0");
  const auto dataset = simulated_dataset(dir, text, "roll");
  const CommandRun r =
      run("calibrate " + dataset.string() + " --out " + (dir.path() / "x.yaml").string() + " --sets 4");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.output, HasSubstr("rotation about one axis only"));
}

TEST(CalibrateCommand, BadOptionsExitTwo) {
  const camstick::testing::TempDir dir;
  const auto dataset = simulated_dataset(dir, short_handeye(10), "tiny");
  const CommandRun solver = run("calibrate " + dataset.string() + " --out x.yaml --solver horaud");
  EXPECT_EQ(solver.exit_code, 2);
  const CommandRun missing = run("calibrate /nonexistent --out x.yaml");
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_THAT(missing.output, HasSubstr("/nonexistent: not a directory"));
}

}  // namespace
}  // namespace camstick::handeye
