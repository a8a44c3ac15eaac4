#include "core/handeye/options.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/config/options_resolver.h"
#include "core/errors.h"
#include "core/handeye/calibrate_dataset.h"
#include "core/io/dataset_io.h"

namespace camstick::handeye {
namespace {

using ::testing::HasSubstr;

CalibrationOptions parse(const std::string& text) {
  io::YamlMap m = io::YamlMap::parse(text, "scenario.yaml");
  return read_calibration_options(m.raw("calibration"), "scenario.yaml");
}

std::string error_of(const std::string& text) {
  try {
    parse(text);
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected an InputError";
  return "";
}

TEST(HandEyeOptions, ReadsEveryKey) {
  const CalibrationOptions o = parse(
      "calibration:\n  solver: daniilidis\n  set_count: 7\n  set_size: 30\n  set_selection: random\n"
      "  selection_seed: 42\n  max_tracking_gap_s: 0.05\n  pair_selection: consecutive\n  min_samples: 4\n"
      "  min_pair_rotation_deg: 2\n  min_rotation_deg: 8\n  min_axis_spread_deg: 3\n"
      "  joint_refinement:\n    enabled: false\n    robust_loss: cauchy\n    robust_scale: 3\n"
      "    tracker_translation_sigma_m: 0.002\n    tracker_rotation_sigma_deg: 0.2\n"
      "    vision_translation_sigma_m: 0.003\n    vision_rotation_sigma_deg: 0.3\n    max_iterations: 7\n");
  EXPECT_EQ(o.solver, "daniilidis");
  EXPECT_EQ(o.set_count, 7);
  EXPECT_EQ(o.set_size, 30);
  EXPECT_EQ(o.set_selection, SetSelection::kRandom);
  EXPECT_EQ(o.selection_seed, 42u);
  EXPECT_DOUBLE_EQ(o.samples.max_tracking_gap_s, 0.05);
  EXPECT_EQ(o.motion.pair_selection, PairSelection::kConsecutive);
  EXPECT_EQ(o.motion.min_samples, 4);
  EXPECT_DOUBLE_EQ(o.motion.min_pair_rotation_deg, 2.0);
  EXPECT_DOUBLE_EQ(o.motion.min_rotation_deg, 8.0);
  EXPECT_DOUBLE_EQ(o.motion.min_axis_spread_deg, 3.0);
  EXPECT_FALSE(o.joint_refinement);
  EXPECT_EQ(o.joint.robust_loss, "cauchy");
  EXPECT_DOUBLE_EQ(o.joint.robust_scale, 3.0);
  EXPECT_DOUBLE_EQ(o.joint.tracker_translation_sigma_m, 0.002);
  EXPECT_DOUBLE_EQ(o.joint.tracker_rotation_sigma_deg, 0.2);
  EXPECT_DOUBLE_EQ(o.joint.vision_translation_sigma_m, 0.003);
  EXPECT_DOUBLE_EQ(o.joint.vision_rotation_sigma_deg, 0.3);
  EXPECT_EQ(o.joint.max_iterations, 7);
}

TEST(HandEyeOptions, AbsentSectionGivesTheDefaults) {
  const CalibrationOptions o = read_calibration_options(YAML::Node(), "scenario.yaml");
  EXPECT_EQ(o.solver, "park");
  EXPECT_EQ(o.set_count, 20);
  EXPECT_EQ(o.set_size, 50);
  EXPECT_TRUE(o.joint_refinement);
}

TEST(HandEyeOptions, RejectsAnUnknownKey) {
  EXPECT_THAT(error_of("calibration:\n  set_cuont: 3\n"), HasSubstr("calibration.set_cuont"));
  EXPECT_THAT(error_of("calibration:\n  joint_refinement:\n    sigma: 3\n"),
              HasSubstr("calibration.joint_refinement.sigma"));
}

TEST(HandEyeOptions, RejectsBadValues) {
  EXPECT_THAT(error_of("calibration:\n  solver: tsia\n"),
              HasSubstr("key 'calibration.solver' is 'tsia' (expected one of:"));
  EXPECT_THAT(error_of("calibration:\n  set_size: 2\n"), HasSubstr("key 'calibration.set_size' is 2"));
  EXPECT_THAT(error_of("calibration:\n  min_pair_rotation_deg: -1\n"),
              HasSubstr("key 'calibration.min_pair_rotation_deg' is -1 (expected in [0, 90])"));
  EXPECT_THAT(error_of("calibration:\n  set_selection: blocks\n"), HasSubstr("calibration.set_selection"));
  EXPECT_THAT(error_of("calibration:\n  min_samples: 40\n  set_size: 30\n"),
              HasSubstr("key 'calibration.set_size' is 30 (expected at least min_samples = 40)"));
  EXPECT_THAT(error_of("calibration: 3\n"), HasSubstr("key 'calibration' is not a mapping"));
}

TEST(HandEyeOptions, ComeFromTheDatasetsEmbeddedScenario) {
  Dataset d;
  d.directory = "/data/run1";
  const auto with = [&](const std::string& text) {
    d.metadata = io::parse_metadata(text, "/data/run1/dataset.yaml");
    return config::resolve_calibration_options({}, d).options;
  };
  EXPECT_EQ(with("source: simulation\nscenario: |\n  name: x\n  calibration:\n    set_count: 3\n").set_count, 3);
  EXPECT_EQ(with("source: recording\n").set_count, 20);
  try {
    // Line 4 of dataset.yaml holds the bad value.
    with("source: simulation\nscenario: |\n  calibration:\n    set_count: x\n");
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("/data/run1/dataset.yaml:4: key 'calibration.set_count'"));
  }
}

}  // namespace
}  // namespace camstick::handeye
