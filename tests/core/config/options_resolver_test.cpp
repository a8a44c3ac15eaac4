// The one resolver of a command's options: the named file, else the dataset's embedded
// scenario, else the defaults, then --set; each result says where it came from.
#include "core/config/options_resolver.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/errors.h"
#include "core/io/atomic_file.h"
#include "core/io/dataset_io.h"
#include "tests/support/temp_dir.h"

namespace camstick::config {
namespace {

using ::testing::HasSubstr;

Dataset with_embedded(const std::string& scenario_text) {
  Dataset d;
  d.directory = "/data/run1";
  d.metadata = io::parse_metadata("source: simulation\nscenario: |\n" + scenario_text, "/data/run1/dataset.yaml");
  return d;
}

TEST(OptionsResolver, TheNamedFileThenTheEmbeddedScenarioThenTheDefaults) {
  const testing::TempDir dir;
  const std::string file = (dir.path() / "fusion.yaml").string();
  io::write_file_atomically(file, "fusion:\n  timeout_s: 0.7\ncalibration:\n  set_count: 4\n");
  const Dataset embedded = with_embedded("  fusion:\n    timeout_s: 0.3\n  calibration:\n    set_count: 6\n");
  const Dataset recorded;

  const auto from_file = resolve_fusion_options({file, {}}, embedded);
  EXPECT_EQ(from_file.options.timeout_s, 0.7);
  EXPECT_EQ(from_file.source, file);
  const auto from_scenario = resolve_fusion_options({}, embedded);
  EXPECT_EQ(from_scenario.options.timeout_s, 0.3);
  EXPECT_EQ(from_scenario.source, "/data/run1/dataset.yaml (embedded scenario)");
  const auto defaults = resolve_fusion_options({}, recorded);
  EXPECT_EQ(defaults.options.timeout_s, fusion::FusionOptions{}.timeout_s);
  EXPECT_EQ(defaults.source, "built-in defaults");
  // The calibration section follows the same rule, with the same labels.
  EXPECT_EQ(resolve_calibration_options({file, {}}, embedded).options.set_count, 4);
  EXPECT_EQ(resolve_calibration_options({}, embedded).source, "/data/run1/dataset.yaml (embedded scenario)");
  EXPECT_EQ(resolve_calibration_options({}, recorded).source, "built-in defaults");
}

TEST(OptionsResolver, OverridesChangeTheSectionAndSaySo) {
  const Dataset embedded = with_embedded("  fusion:\n    timeout_s: 0.3\n");
  const auto r = resolve_fusion_options({"", parse_overrides({"fusion.timeout_s=0.5"})}, embedded);
  EXPECT_EQ(r.options.timeout_s, 0.5);
  EXPECT_EQ(r.source, "/data/run1/dataset.yaml (embedded scenario) --set fusion.timeout_s=0.5");
  try {
    resolve_fusion_options({"", parse_overrides({"fusion.timeout_s=-1"})}, embedded);
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("--set fusion.timeout_s=-1"));
  }
  EXPECT_THROW(resolve_fusion_options({"", parse_overrides({"rates.tracking_hz=1"})}, embedded), InputError);
}

TEST(OptionsResolver, ANamedFileWithoutTheSectionIsBadInput) {
  const testing::TempDir dir;
  const std::string file = (dir.path() / "other.yaml").string();
  io::write_file_atomically(file, "name: x\n");
  try {
    resolve_calibration_options({file, {}}, Dataset{});
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr(file + ": no 'calibration' mapping"));
  }
}

}  // namespace
}  // namespace camstick::config
