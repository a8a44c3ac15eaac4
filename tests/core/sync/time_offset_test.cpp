#include "core/sync/time_offset.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/errors.h"
#include "core/geometry/so3.h"
#include "sim/motion.h"
#include "sim/simulator.h"

namespace camstick::sync {
namespace {

sim::Scenario handeye_scenario() {
  return sim::load_scenario(std::string(CAMSTICK_SOURCE_DIR) + "/scenarios/paper_handeye.yaml");
}

// The a priori standard error: the rotation residual changes with the offset at the
// camera's angular velocity omega_C (its mean is absorbed by the fitted hand-eye
// rotation), against the vision noise sigma_v per axis: var = sigma_v^2 / sum |omega - mean|^2.
double predicted_std(const sim::Scenario& s, const sim::SimulatedDataset& d, double sigma_v) {
  const auto motion = sim::make_motion(s, d.seed);
  std::vector<Eigen::Vector3d> w;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const StampedPose& image : d.measured.target_in_camera) {
    w.push_back(sim::kinematics(*motion, image.t_s - s.rates.camera_time_offset_s, s.stick.T_S_C).omega_F);
    mean += w.back();
  }
  mean /= static_cast<double>(w.size());
  double sum = 0.0;
  for (const Eigen::Vector3d& v : w) sum += (v - mean).squaredNorm();
  return sigma_v / std::sqrt(sum);
}

// A 140 s calibration recording with image stamps 4 ms late: the estimate is within 4
// predicted standard errors (about 0.5 ms each) of the truth, its own standard error
// agrees with the prediction (the residual variance is estimated from ~3000 components:
// a few per cent; the smoothed tracking adds a little noise: 25 % allows both), and the
// hand-eye rotation it finds is within 4 sigma of the truth (sigma_v / sqrt(n) per axis).
TEST(TimeOffset, RecoversAnInjectedOffsetOfAFewMilliseconds) {
  sim::Scenario s = handeye_scenario();
  s.rates.camera_time_offset_s = 0.004;
  const sim::SimulatedDataset d = sim::simulate(s, 2);
  const double sigma_v = 0.1 * M_PI / 180.0;  // the scenario's vision noise per axis
  const TimeOffsetEstimate e = estimate_time_offset(d.measured.controller_1, d.measured.target_in_camera);
  const double sigma = predicted_std(s, d, sigma_v);
  EXPECT_LT(sigma, 1e-3);
  EXPECT_NEAR(e.offset_s, 0.004, 4.0 * sigma);
  EXPECT_NEAR(e.std_s, sigma, 0.25 * sigma);
  EXPECT_EQ(e.images_used, static_cast<long>(d.measured.target_in_camera.size()));
  EXPECT_LT(so3::angle(e.R_H_C.transpose() * d.T_H1_C.linear()),
            4.0 * std::sqrt(3.0) * sigma_v / std::sqrt(static_cast<double>(e.images_used)));
  // Residual per axis: the vision noise, plus a little of the smoothed tracking.
  EXPECT_NEAR(e.residual_rms_rad, sigma_v, 0.1 * sigma_v);
}

TEST(TimeOffset, TooFewImagesIsADegenerateInput) {
  sim::Scenario s = handeye_scenario();
  s.durations_s = {2.0};
  s.dataset_count = 1;
  const sim::SimulatedDataset d = sim::simulate(s, 1);
  try {
    estimate_time_offset(d.measured.controller_1, d.measured.target_in_camera);
    FAIL() << "no error";
  } catch (const DegenerateInputError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("images overlap the tracking (need 20)"));
  }
}

TEST(TimeOffset, OptionsValidationNamesTheField) {
  TimeOffsetOptions o;
  o.grid_step_s = 1.0;
  try {
    o.validate();
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "time offset option 'grid_step_s' is 1 (expected in (0, max_offset_s])");
  }
}

}  // namespace
}  // namespace camstick::sync
