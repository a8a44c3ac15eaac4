#include "sim/scenario.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/errors.h"
#include "core/geometry/so3.h"
#include "tests/support/scenario_text.h"

namespace camstick::sim {
namespace {

using ::testing::HasSubstr;
using testing::replaced;

std::string load_error(const std::string& text) {
  try {
    parse_scenario(text, "bad.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(Scenario, DefaultScenariosLoadWithThePapersGeometry) {
  for (const char* file : {"paper_square.yaml", "paper_handeye.yaml"}) {
    const Scenario s = load_scenario(std::string(CAMSTICK_SOURCE_DIR) + "/scenarios/" + file);
    const Pose T_H1_H2 = s.stick.T_S_H1.inverse() * s.stick.T_S_H2;
    EXPECT_NEAR(T_H1_H2.translation().norm(), 0.526, 1e-12) << file;
    EXPECT_NEAR(so3::angle(T_H1_H2.linear()) * 180.0 / M_PI, 179.5, 1e-9) << file;
    // The camera 0.9 m below the controllers' midpoint, looking horizontally (z_C level).
    const Eigen::Vector3d midpoint = 0.5 * (s.stick.T_S_H1.translation() + s.stick.T_S_H2.translation());
    EXPECT_NEAR((s.stick.T_S_C.translation() - midpoint).z(), -0.9, 1e-12);
    EXPECT_NEAR((s.stick.T_S_C.linear() * Eigen::Vector3d::UnitZ()).z(), 0.0, 1e-12);
    EXPECT_EQ(s.rates.tracking_hz, 250.0);
    EXPECT_EQ(s.rates.camera_hz, 7.7);
    EXPECT_EQ(static_cast<int>(s.durations_s.size()), s.dataset_count);
  }
}

TEST(Scenario, MalformedYamlNamesTheLine) {
  const std::string text = replaced(testing::scenario_text("paper_square.yaml"), "  edge_m: 1.0", "  edge_m: [1.0");
  EXPECT_THAT(load_error(text), HasSubstr("bad.yaml:"));
  EXPECT_THAT(load_error(text), HasSubstr("malformed YAML"));
}

TEST(Scenario, UnknownKeyIsRejectedWithFileLineAndKey) {
  const std::string text =
      replaced(testing::scenario_text("paper_square.yaml"), "  edge_m: 1.0", "  edge_m: 1.0\n  edge_length: 2.0");
  EXPECT_THAT(load_error(text), HasSubstr("unknown key 'motion.edge_length'"));
  EXPECT_THAT(load_error(replaced(testing::scenario_text("paper_square.yaml"), "seed:", "sead: 1\nseed:")),
              HasSubstr("bad.yaml:"));
}

TEST(Scenario, MissingKeyIsRejected) {
  const std::string text = replaced(testing::scenario_text("paper_square.yaml"), "  camera_hz: 7.7\n", "");
  EXPECT_THAT(load_error(text), HasSubstr("missing key 'rates.camera_hz'"));
}

TEST(Scenario, NegativeRateIsRejected) {
  const std::string text =
      replaced(testing::scenario_text("paper_square.yaml"), "tracking_hz: 250", "tracking_hz: -250");
  const std::string error = load_error(text);
  EXPECT_THAT(error, HasSubstr("key 'rates.tracking_hz' is -250 (expected in [1, 10000])"));
  EXPECT_THAT(error, ::testing::MatchesRegex("bad\\.yaml:[0-9]+: .*"));
}

TEST(Scenario, OutOfRangeAndWrongTypesAreRejected) {
  const std::string base = testing::scenario_text("paper_square.yaml");
  EXPECT_THAT(load_error(replaced(base, "translation_sigma_m: 0.001", "translation_sigma_m: .nan")),
              HasSubstr("expected a finite number"));
  EXPECT_THAT(load_error(replaced(base, "profile: paper", "profile: gaussian")),
              HasSubstr("key 'tracker_noise.profile' is 'gaussian' (expected one of: drift, dropouts, lighthouse, "
                        "none, outliers, paper, vive-real)"));
  EXPECT_THAT(load_error(replaced(base, "type: square", "type: circle")), HasSubstr("'motion.type' is 'circle'"));
  EXPECT_THAT(load_error(replaced(base, "durations_s: [112, 124, 131, 138, 119]", "durations_s: [112, 124]")),
              HasSubstr("key 'datasets.durations_s'"));
  EXPECT_THAT(load_error(replaced(base, "cx_px: 799.5", "cx_px: 2000")), HasSubstr("camera.cx_px is 2000"));
}

TEST(Scenario, MissingFileIsAnInputError) { EXPECT_THROW(load_scenario("/nonexistent/scenario.yaml"), InputError); }

TEST(Scenario, DatasetSeedsDiffer) {
  EXPECT_NE(dataset_seed(1, 1), dataset_seed(1, 2));
  EXPECT_NE(dataset_seed(1, 1), dataset_seed(2, 1));
  EXPECT_EQ(dataset_seed(7, 3), dataset_seed(7, 3));
}

}  // namespace
}  // namespace camstick::sim
