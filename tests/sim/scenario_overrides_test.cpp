#include "sim/scenario_overrides.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>

#include "core/errors.h"
#include "core/handeye/options.h"
#include "core/io/atomic_file.h"
#include "sim/simulator.h"
#include "tests/support/run_camstick.h"
#include "tests/support/scenario_text.h"
#include "tests/support/temp_dir.h"

namespace camstick::sim {
namespace {

using config::overridden_section;
using config::parse_overrides;
using ::testing::HasSubstr;
using ::testing::Not;

const std::string kSquare = std::string(CAMSTICK_SOURCE_DIR) + "/scenarios/paper_square.yaml";

std::string load_error(const std::vector<std::string>& sets) {
  try {
    load_scenario(kSquare, parse_overrides(sets));
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(ScenarioOverrides, SetScalarsSequencesIndicesAndOptionalKeys) {
  const Scenario s =
      load_scenario(kSquare, parse_overrides({"rates.tracking_hz=120", "datasets.durations_s=[3]", "datasets.count=2",
                                              "stick.T_S_C.t.2=-0.8", "rates.camera_jitter_s=0.001", "seed=7"}));
  EXPECT_EQ(s.rates.tracking_hz, 120.0);
  EXPECT_EQ(s.dataset_count, 2);
  EXPECT_EQ(s.durations_s, (std::vector<double>{3.0, 3.0}));
  EXPECT_DOUBLE_EQ(s.stick.T_S_C.translation().z(), -0.8);
  EXPECT_EQ(s.rates.camera_jitter_s, 0.001);
  EXPECT_EQ(s.seed, 7u);
  // Untouched keys keep the file's values.
  EXPECT_EQ(s.rates.camera_hz, 7.7);
  EXPECT_DOUBLE_EQ(s.stick.T_S_H1.translation().y(), 0.263);
  // The embedded text (what dataset.yaml records) is the overridden scenario and says so.
  EXPECT_THAT(s.source_text, HasSubstr("--set rates.tracking_hz=120"));
  EXPECT_EQ(parse_scenario(s.source_text, "again").rates.tracking_hz, 120.0);
}

TEST(ScenarioOverrides, GiveTheSameRunAsTheEditedFile) {
  // Independent route: the file's text edited by hand, through the plain reader.
  std::string edited =
      testing::replaced(testing::scenario_text("paper_square.yaml"), "tracking_hz: 250", "tracking_hz: 100");
  edited = testing::replaced(edited, "durations_s: [112, 124, 131, 138, 119]", "durations_s: [2.0]");
  edited = testing::replaced(edited, "count: 5", "count: 1");
  const Scenario by_hand = parse_scenario(edited, "edited.yaml");
  const Scenario by_set = load_scenario(
      kSquare, parse_overrides({"rates.tracking_hz=100", "datasets.durations_s=[2.0]", "datasets.count=1"}));
  const SimulatedDataset a = simulate(by_hand, 1), b = simulate(by_set, 1);
  ASSERT_EQ(a.measured.controller_1.size(), b.measured.controller_1.size());
  EXPECT_EQ(a.measured.controller_1.size(), 201u);  // 2 s at 100 Hz, both ends
  for (size_t i = 0; i < a.measured.controller_1.size(); ++i) {
    EXPECT_EQ(a.measured.controller_1[i].t_s, b.measured.controller_1[i].t_s);
    EXPECT_TRUE(a.measured.controller_1[i].pose.isApprox(b.measured.controller_1[i].pose, 0.0));
  }
}

TEST(ScenarioOverrides, UnknownKeysAndBadValuesNameTheKey) {
  EXPECT_THAT(load_error({"rates.trackin_hz=100"}), HasSubstr("rates.trackin_hz"));
  EXPECT_THAT(load_error({"rates.tracking_hz=-5"}), HasSubstr("key 'rates.tracking_hz'"));
  EXPECT_THAT(load_error({"rates.tracking_hz=fast"}), HasSubstr("key 'rates.tracking_hz'"));
  EXPECT_THAT(load_error({"motion.edge_mm=2"}), HasSubstr("motion.edge_mm"));
  EXPECT_THAT(load_error({"fusion.eskf.jerk=1"}), HasSubstr("fusion.eskf.jerk"));
  EXPECT_THAT(load_error({"calibration.set_count=0"}), HasSubstr("set_count"));
  EXPECT_THAT(load_error({"rates.tracking_hz.x=1"}), HasSubstr("'rates.tracking_hz' is a value"));
  EXPECT_THAT(load_error({"stick.T_S_C.t.3=1"}), HasSubstr("sequence of 3 elements"));
  EXPECT_THAT(load_error({"rates.tracking_hz"}), HasSubstr("expected key.path=value"));
  EXPECT_THAT(load_error({"rates.tracking_hz=1", "rates.tracking_hz=2"}), HasSubstr("set twice"));
  EXPECT_THAT(load_error({"rates..x=1"}), HasSubstr("empty part"));
  EXPECT_THAT(load_error({"rates.tracking_hz=[1, 2"}), HasSubstr("not valid YAML"));
  EXPECT_EQ(load_error({"rates.tracking_hz=100"}), "no error");
}

// An error in a key that no --set touched names the line of the file, as without --set
// (the overrides are applied to the parsed file, not to re-emitted text).
TEST(ScenarioOverrides, ErrorsElsewhereKeepTheLineOfTheFile) {
  const testing::TempDir dir;
  std::string text = io::read_file(kSquare);
  const size_t at = text.find("\n  timeout_s:");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 12, "\n  tmeout_s");
  const int line = 2 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
  const std::string path = (dir.path() / "typo.yaml").string();
  io::write_file_atomically(path, text);
  try {
    load_scenario(path, parse_overrides({"seed=3"}));  // the fusion section is read at load
    FAIL() << "the typo was accepted";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(),
                HasSubstr(path + " --set seed=3:" + std::to_string(line) + ": unknown key 'fusion.tmeout_s'"));
  }
}

TEST(ScenarioOverrides, SectionOverridesStayInTheirSection) {
  YAML::Node section = YAML::Load("{set_count: 20, set_size: 50}");
  const YAML::Node changed =
      overridden_section(section, "calibration", parse_overrides({"calibration.set_size=10"}), "x.yaml");
  EXPECT_EQ(changed["set_size"].as<int>(), 10);
  EXPECT_EQ(section["set_size"].as<int>(), 50);  // a copy: the source is unchanged
  EXPECT_THROW(overridden_section(section, "calibration", parse_overrides({"rates.tracking_hz=1"}), "x.yaml"),
               InputError);
}

// An overridden value has no line in any file: an error about it names the --set
// argument instead (a key that was not overridden keeps its file line).
TEST(ScenarioOverrides, AnErrorAboutAnOverriddenKeyNamesTheSetArgument) {
  const std::string file = std::string(CAMSTICK_SOURCE_DIR) + "/scenarios/paper_square.yaml";
  try {
    load_scenario(file, parse_overrides({"seed=3", "rates.tracking_hz=-5"}));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), ::testing::StartsWith(file + ": --set rates.tracking_hz=-5: key 'rates.tracking_hz' is -5"));
  }
  try {
    load_scenario(file, parse_overrides({"rates.bogus=5"}));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), ::testing::StartsWith(file + ": --set rates.bogus=5: unknown key 'rates.bogus'"));
  }
  try {
    load_scenario(file, parse_overrides({"datasets.count=1"}));  // durations_s keeps its five entries
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("--set datasets.count=1:"));  // the source name lists the overrides
    EXPECT_THAT(e.what(), HasSubstr("key 'datasets.durations_s'"));
    EXPECT_THAT(e.what(), ::testing::Not(HasSubstr(": --set datasets.count=1: key")));
  }
}

TEST(ScenarioOverrides, CommandsExitTwoWithOneLineNamingTheKey) {
  const testing::TempDir dir;
  const std::string out = (dir.path() / "d").string();
  const auto simulate_bad =
      testing::run_camstick("simulate " + kSquare + " --out " + out + " --set rates.tracking_hz=-1");
  EXPECT_EQ(simulate_bad.exit_code, 2);
  EXPECT_THAT(simulate_bad.output, HasSubstr("rates.tracking_hz"));
  EXPECT_EQ(std::count(simulate_bad.output.begin(), simulate_bad.output.end(), '\n'), 1);
  const auto reproduce_bad =
      testing::run_camstick("reproduce --only E1 --no-figures --quiet --out " + out + " --set rates.no_such_key=1");
  EXPECT_EQ(reproduce_bad.exit_code, 2);
  EXPECT_THAT(reproduce_bad.output, HasSubstr("rates.no_such_key"));
  // A good override is used: a 1 s dataset at 50 Hz has 51 samples per controller.
  const auto good = testing::run_camstick("simulate --set rates.tracking_hz=50 --set datasets.count=1 " + kSquare +
                                          " --set datasets.durations_s=[1] --out " + out);
  ASSERT_EQ(good.exit_code, 0) << good.output;
  EXPECT_THAT(good.output, HasSubstr("51 + 51 controller samples"));
  const auto calibrate_bad = testing::run_camstick("calibrate " + out + " --out " + (dir.path() / "h.yaml").string() +
                                                   " --set calibration.set_sizes=3");
  EXPECT_EQ(calibrate_bad.exit_code, 2);
  EXPECT_THAT(calibrate_bad.output, HasSubstr("calibration.set_sizes"));
  const auto fuse_bad =
      testing::run_camstick("fuse " + out + " --calib " + out + "/truth/handeye.yaml --set rates.tracking_hz=1");
  EXPECT_EQ(fuse_bad.exit_code, 2);
  EXPECT_THAT(fuse_bad.output, HasSubstr("only the 'fusion' section"));
  const auto fuse_bad_value = testing::run_camstick("fuse " + out + " --calib " + out +
                                                    "/truth/handeye.yaml --set fusion.eskf.gate_probability=2");
  EXPECT_EQ(fuse_bad_value.exit_code, 2);
  EXPECT_THAT(fuse_bad_value.output, HasSubstr("fusion.eskf.gate_probability"));
}

}  // namespace
}  // namespace camstick::sim
