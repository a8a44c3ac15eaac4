// `camstick fuse` and the library call under it: a simulated dataset with its perfect
// hand-eye file, fused; the per-image CSV carries pose, covariance and validity.
#include "core/fusion/dataset_fusion.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <sstream>

#include "core/errors.h"
#include "core/io/atomic_file.h"
#include "core/io/dataset_io.h"
#include "tests/core/fusion/fusion_test_support.h"
#include "tests/support/run_camstick.h"
#include "tests/support/temp_dir.h"

namespace camstick::fusion {
namespace {

using ::testing::HasSubstr;

Dataset short_dataset(const testing::TempDir& dir) {
  sim::Scenario scenario = testing::paper_square(8.0);
  const sim::SimulatedDataset d = sim::simulate(scenario, 1);
  sim::write_dataset(d, scenario, dir.path() / "ds");
  return io::load_dataset(dir.path() / "ds");
}

TEST(DatasetFusion, AnswersEveryTrackingStampAndEveryImage) {
  const testing::TempDir dir;
  const Dataset ds = short_dataset(dir);
  const CalibrationFile calibration = io::read_calibration(ds.directory / "truth/handeye.yaml");
  const FusionOptions o;
  for (bool smooth : {false, true}) {
    const DatasetFusion r = fuse_dataset(ds, calibration, o, "eskf", smooth);
    EXPECT_EQ(r.filter, smooth ? "rts-eskf" : "eskf");
    EXPECT_EQ(r.at_tracking.size(), ds.controller_1.size());
    ASSERT_EQ(r.at_images.size(), ds.images.size());
    for (size_t k = 0; k < ds.images.size(); ++k) {
      EXPECT_DOUBLE_EQ(r.at_images[k].t_s, ds.images[k].t_s);
      ASSERT_TRUE(r.at_images[k].valid);
      // Against the truth at the exposure: within 5 sigma of the filter's own covariance
      // per translation axis (the E4 errors are about 1 sigma).
      const Eigen::Vector3d e = r.at_images[k].T_W_C.inverse() * ds.truth->camera_at_images[k].pose.translation();
      for (int i = 0; i < 3; ++i) EXPECT_LT(std::abs(e[i]), 5.0 * std::sqrt(r.at_images[k].covariance(i, i)));
    }
  }
  EXPECT_THROW(fuse_dataset(ds, calibration, o, "average", true), InputError);
  EXPECT_THROW(fuse_dataset(ds, calibration, o, "nope", false), InputError);
}

TEST(DatasetFusion, CsvHasPoseCovarianceAndValidityAndNanForInvalidRows) {
  std::vector<ImageStamp> images = {{1.5, "a.png"}, {2.0, "b.png"}};
  CameraEstimate good;
  good.t_s = 1.5;
  good.T_W_C.translation() << 1.0, 2.0, 3.0;
  good.covariance = Matrix6d::Identity() * 2.0;
  good.valid = true;
  good.status = CameraEstimate::Status::kValid;
  CameraEstimate bad;
  bad.t_s = 2.0;
  bad.status = CameraEstimate::Status::kTimedOut;
  const std::string csv = format_groundtruth_csv(images, {good, bad});
  std::istringstream lines(csv);
  std::string header, row1, row2;
  std::getline(lines, header);
  std::getline(lines, row1);
  std::getline(lines, row2);
  EXPECT_THAT(header, HasSubstr("timestamp_s,image,tx,ty,tz,qx,qy,qz,qw,c00,c01"));
  EXPECT_THAT(header, HasSubstr("c55,valid,status"));
  const auto fields = [](const std::string& line) { return std::count(line.begin(), line.end(), ',') + 1; };
  EXPECT_EQ(fields(header), 2 + 7 + 36 + 2);
  EXPECT_EQ(fields(row1), fields(header));
  EXPECT_EQ(fields(row2), fields(header));
  EXPECT_THAT(row1, HasSubstr("1.500000000,a.png,1,2,3,0,0,0,1,2,0,"));
  EXPECT_THAT(row1, HasSubstr(",1,valid"));
  EXPECT_THAT(row2, HasSubstr("2.000000000,b.png,nan,"));
  EXPECT_THAT(row2, HasSubstr(",0,timed_out"));
}

// The command end to end: exit 0, both files written, every rejection reason printed;
// an unknown filter is bad input (exit 2) with a message naming the known ones.
TEST(FuseCommand, WritesTheTrajectoryAndTheGroundTruthPerImage) {
  const testing::TempDir dir;
  short_dataset(dir);
  const std::string ds = (dir.path() / "ds").string();
  const std::string out = (dir.path() / "out").string();
  const testing::CommandRun run =
      testing::run_camstick({"fuse", ds, "--calib", ds + "/truth/handeye.yaml", "--smooth", "--out", out});
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const std::string& text = run.output;
  EXPECT_THAT(text, HasSubstr("filter rts-eskf"));
  EXPECT_THAT(text, HasSubstr("out_of_order 0"));
  EXPECT_THAT(text, HasSubstr("outlier "));
  const Trajectory trajectory = io::read_tum(out + "/camera.tum");
  EXPECT_EQ(trajectory.size(), 2001u);  // 8 s at 250 Hz
  EXPECT_THAT(io::read_file(out + "/groundtruth_per_image.csv"), HasSubstr("000000.png"));
  const testing::CommandRun bad =
      testing::run_camstick({"fuse", ds, "--calib", ds + "/truth/handeye.yaml", "--filter", "kalman"});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_THAT(bad.output,
              HasSubstr("unknown filter 'kalman' (expected one of: controller1, controller2, average, paper-ukf, "));
}

// On a tracker whose fusion options say its error is correlated (vive_real_square.yaml),
// `fuse` with a white-noise filter warns that its covariances understate the error, and
// each output set names the error model its filter used.
TEST(FuseCommand, WarnsWhenAWhiteNoiseFilterMeetsACorrelatedTrackerError) {
  const testing::TempDir dir;
  sim::Scenario scenario = sim::load_scenario(std::string(CAMSTICK_SOURCE_DIR) + "/scenarios/vive_real_square.yaml");
  scenario.durations_s[0] = 6.0;
  sim::write_dataset(sim::simulate(scenario, 1), scenario, dir.path() / "ds");  // with the IMU streams
  const std::string ds = (dir.path() / "ds").string();
  const auto out = [&](const std::string& filter) { return (dir.path() / filter).string(); };
  const auto fuse_with = [&](const std::string& filter) {
    return testing::run_camstick(
        {"fuse", ds, "--calib", ds + "/truth/handeye.yaml", "--filter", filter, "--out", out(filter)});
  };
  for (const std::string white_filter : {"eskf", "imu-eskf"}) {
    const testing::CommandRun white = fuse_with(white_filter);
    ASSERT_EQ(white.exit_code, 0) << white.output;
    EXPECT_THAT(white.output,
                HasSubstr("camstick: warning: the fusion options give the tracker error a correlation time of 0.954"));
    EXPECT_THAT(io::read_file(out(white_filter) + "/manifest.json"), HasSubstr("\"white\""));
  }
  for (const std::string modelled_filter : {"eskf-gm", "imu-eskf-gm"}) {
    const testing::CommandRun modelled = fuse_with(modelled_filter);
    ASSERT_EQ(modelled.exit_code, 0) << modelled.output;
    EXPECT_THAT(modelled.output, ::testing::Not(HasSubstr("warning")));
    EXPECT_THAT(io::read_file(out(modelled_filter) + "/manifest.json"),
                HasSubstr("Gauss-Markov, correlation time 0.954 s"));
  }
}

}  // namespace
}  // namespace camstick::fusion
