#include "core/fusion/fusion_yaml.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/errors.h"
#include "sim/scenario.h"

namespace camstick::fusion {
namespace {

using ::testing::HasSubstr;

FusionOptions parse(const std::string& text) { return read_fusion_options(YAML::Load(text)["fusion"], "test.yaml"); }

TEST(FusionYaml, ReadsThePaperScenarioSection) {
  const sim::Scenario s = sim::load_scenario(std::string(CAMSTICK_SOURCE_DIR) + "/scenarios/paper_square.yaml");
  const FusionOptions o = s.fusion_options;
  EXPECT_DOUBLE_EQ(o.controller_noise.translation_sigma_m, 0.001);
  EXPECT_NEAR(o.controller_noise.rotation_sigma_rad, 0.1 * M_PI / 180.0, 1e-15);
  EXPECT_DOUBLE_EQ(o.timeout_s, 0.1);
  EXPECT_DOUBLE_EQ(o.paper_ukf.alpha, 0.001);
  EXPECT_DOUBLE_EQ(o.paper_ukf.beta, 2.0);
  EXPECT_DOUBLE_EQ(o.paper_ukf.process_noise_per_s[0], 0.05);
  EXPECT_DOUBLE_EQ(o.paper_ukf.process_noise_per_s[14], 0.015);
  EXPECT_DOUBLE_EQ(o.eskf.jerk_psd_m2_s5, 3e-5);
  EXPECT_DOUBLE_EQ(o.eskf.angular_acceleration_psd_rad2_s3, 1e-5);
  EXPECT_DOUBLE_EQ(o.eskf.gate_probability, 0.9999);
}

TEST(FusionYaml, AbsentSectionGivesTheDefaults) {
  const FusionOptions o = read_fusion_options(YAML::Node(), "none.yaml");
  EXPECT_DOUBLE_EQ(o.timeout_s, FusionOptions{}.timeout_s);
  EXPECT_DOUBLE_EQ(o.eskf.jerk_psd_m2_s5, FusionOptions{}.eskf.jerk_psd_m2_s5);
}

// The plausibility rules and the validity bound are a user's to state (a faster stick, a
// looser bound), and an unknown key lists them among the keys there are.
TEST(FusionYaml, ReadsThePlausibilityRulesAndTheValidityBound) {
  const FusionOptions o = parse(
      "fusion:\n  max_position_sigma_m: 0.02\n  max_rotation_sigma_deg: 2\n  agreement_window_s: 0.01\n"
      "  max_speed_m_s: 3\n  max_angular_speed_deg_s: 720\n");
  EXPECT_DOUBLE_EQ(o.max_position_sigma_m, 0.02);
  EXPECT_NEAR(o.max_rotation_sigma_rad, 2.0 * M_PI / 180.0, 1e-15);
  EXPECT_DOUBLE_EQ(o.agreement_window_s, 0.01);
  EXPECT_DOUBLE_EQ(o.max_speed_m_s, 3.0);
  EXPECT_NEAR(o.max_angular_speed_rad_s, 4.0 * M_PI, 1e-12);
  try {
    parse("fusion:\n  max_sped_m_s: 3\n");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("unknown key 'fusion.max_sped_m_s'"));
    for (const char* key : {"agreement_window_s", "max_angular_speed_deg_s", "max_position_sigma_m",
                            "max_rotation_sigma_deg", "max_speed_m_s", "timeout_s"}) {
      EXPECT_THAT(e.what(), HasSubstr(key));
    }
  }
}

// The IMU noise the imu-eskf filter assumes, in the keys (and units) of a scenario's `imu:`
// section, and the covariance scale of samples that carry their own.
TEST(FusionYaml, ReadsTheImuNoiseAndTheSampleCovarianceScale) {
  const FusionOptions o = parse(
      "fusion:\n  controller_noise: {sample_covariance_scale: 20}\n"
      "  imu: {gyro_noise_density_deg_s_sqrt_hz: 0.02, gyro_bias_walk_deg_s2_sqrt_hz: 0.006,\n"
      "        gyro_initial_bias_deg_s: 0.3, accel_noise_density_m_s2_sqrt_hz: 0.002,\n"
      "        accel_bias_walk_m_s3_sqrt_hz: 0.0003, accel_initial_bias_m_s2: 0.05, initial_velocity_m_s: 0.2}\n");
  EXPECT_DOUBLE_EQ(o.controller_noise.sample_covariance_scale, 20.0);
  EXPECT_NEAR(o.imu.gyro_noise_density, 0.02 * M_PI / 180.0, 1e-18);
  EXPECT_NEAR(o.imu.gyro_bias_walk, 0.006 * M_PI / 180.0, 1e-18);
  EXPECT_NEAR(o.imu.initial_gyro_bias_sigma, 0.3 * M_PI / 180.0, 1e-18);
  EXPECT_DOUBLE_EQ(o.imu.accel_noise_density, 0.002);
  EXPECT_DOUBLE_EQ(o.imu.accel_bias_walk, 0.0003);
  EXPECT_DOUBLE_EQ(o.imu.initial_accel_bias_sigma, 0.05);
  EXPECT_DOUBLE_EQ(o.imu.initial_velocity_sigma, 0.2);
  EXPECT_DOUBLE_EQ(FusionOptions{}.controller_noise.sample_covariance_scale, 1.0);
  try {
    parse("fusion:\n  imu:\n    gyro_noise: 1\n");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("test.yaml:3"));
    EXPECT_THAT(e.what(), HasSubstr("fusion.imu.gyro_noise"));
  }
  EXPECT_THROW(parse("fusion:\n  controller_noise: {sample_covariance_scale: 0.5}\n"), InputError);
}

// The tracker error's correlation time and white fraction that eskf-gm models: 0 unless given.
TEST(FusionYaml, ReadsTheTrackerErrorsCorrelationTime) {
  const FusionOptions o = parse("fusion:\n  controller_noise: {correlation_time_s: 0.954}\n");
  EXPECT_DOUBLE_EQ(o.controller_noise.correlation_time_s, 0.954);
  EXPECT_DOUBLE_EQ(FusionOptions{}.controller_noise.correlation_time_s, 0.0);
  EXPECT_DOUBLE_EQ(parse("fusion:\n  controller_noise: {white_fraction: 0.1}\n").controller_noise.white_fraction, 0.1);
  EXPECT_THROW(parse("fusion:\n  controller_noise: {white_fraction: 1}\n"), InputError);
  try {
    parse("fusion:\n  controller_noise: {correlation_time_s: -1}\n");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("correlation_time_s"));
  }
}

TEST(FusionYaml, ErrorsNameTheFileLineAndKey) {
  try {
    parse("fusion:\n  timeout_s: 0.1\n  eskf:\n    jerk_psd: 1.0\n");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("test.yaml:4: unknown key 'fusion.eskf.jerk_psd'"));
  }
  try {
    parse("fusion:\n  eskf: {gate_probability: 1.5}\n");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("key 'fusion.eskf.gate_probability' is 1.5 (expected in ["));
  }
  try {
    parse("fusion:\n  paper_ukf: {process_noise_per_s: [1, 2, 3]}\n");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("fusion.paper_ukf.process_noise_per_s"));
  }
}

TEST(FusionOptions, ValidationNamesTheField) {
  FusionOptions o;
  o.eskf.jerk_psd_m2_s5 = 0.0;
  try {
    o.validate();
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "fusion option 'eskf.jerk_psd_m2_s5' is 0 (expected > 0)");
  }
}

}  // namespace
}  // namespace camstick::fusion
