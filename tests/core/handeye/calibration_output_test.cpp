#include "core/handeye/calibration_output.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "core/io/calibration_file.h"
#include "tests/core/handeye/solver_test_support.h"
#include "tests/support/temp_dir.h"

namespace camstick::handeye::testing {
namespace {

SampleSet noisy_samples() {
  SampleSet s;
  s.samples = make_samples(paper_noise_spec(2, 100));
  s.rejected[reason::kTrackingGap1] = 3;
  s.rejected[reason::kTargetNotDetected] = 5;
  return s;
}

// What camstick calibrate writes is what camstick fuse reads back: poses to 1e-15
// (17 significant digits), covariances exactly as printed, counts and reasons.
TEST(HandEyeOutput, RoundTripsThroughTheCalibrationFile) {
  const SampleSet samples = noisy_samples();
  CalibrationOptions o;
  o.set_count = 4;
  o.set_size = 25;
  const HandEyeCalibration c = calibrate(samples.samples, o);
  const camstick::testing::TempDir dir;
  const auto path = dir.path() / "handeye.yaml";
  write_handeye_file(path, "# a comment line", c, samples, std::nullopt);
  const CalibrationFile file = io::read_calibration(path);
  EXPECT_TRUE(file.T_H1_C.isApprox(c.joint->T_H1_C, 1e-15));
  EXPECT_TRUE(file.T_H2_C.isApprox(c.joint->T_H2_C, 1e-15));
  ASSERT_TRUE(file.T_W_B);
  EXPECT_TRUE(file.T_W_B->isApprox(c.joint->T_W_B, 1e-15));
  ASSERT_TRUE(file.covariance_H1_C && file.covariance_H2_C);
  EXPECT_TRUE(file.covariance_H1_C->isApprox(c.joint->covariance_H1_C(), 1e-15));
  EXPECT_TRUE(file.covariance_H2_C->isApprox(c.joint->covariance_H2_C(), 1e-15));
  EXPECT_EQ(file.samples_used, 100);
  EXPECT_EQ(file.samples_rejected, 8);
  EXPECT_EQ(file.rejection_reasons.at(reason::kTrackingGap1), 3);
  EXPECT_EQ(file.rejection_reasons.at(reason::kTargetNotDetected), 5);
  EXPECT_NE(file.method.find("park, 4 sets of 25"), std::string::npos);
}

// Without the joint refinement only the set samples are used; the others are counted.
TEST(HandEyeOutput, CountsSamplesOutsideTheSetsWithoutJointRefinement) {
  const SampleSet samples = noisy_samples();
  CalibrationOptions o;
  o.set_count = 3;
  o.set_size = 30;
  o.joint_refinement = false;
  const HandEyeCalibration c = calibrate(samples.samples, o);
  const CalibrationFile file = to_calibration_file(c, samples);
  EXPECT_EQ(file.samples_used, 90);
  EXPECT_EQ(file.rejection_reasons.at("not_in_any_set"), 10);
  EXPECT_EQ(file.samples_rejected, 18);
  EXPECT_FALSE(file.T_W_B);
  ASSERT_TRUE(file.covariance_H1_C);
  EXPECT_TRUE(file.covariance_H1_C->isApprox(*c.controllers[0].combined.covariance));
}

}  // namespace
}  // namespace camstick::handeye::testing
