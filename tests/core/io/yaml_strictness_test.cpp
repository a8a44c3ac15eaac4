// YAML read through YamlMap, the one entry point: duplicate and non-scalar keys, unknown
// keys (with every key the reader knows in "expected one of"), non-scalar values, and no
// yaml-cpp exception escaping as anything but an InputError naming FILE:LINE.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/errors.h"
#include "core/fusion/fusion_yaml.h"
#include "core/io/atomic_file.h"
#include "core/io/calibration_file.h"
#include "core/io/yaml_map.h"
#include "sim/scenario.h"
#include "sim/simulator.h"
#include "tests/support/scenario_text.h"
#include "tests/support/temp_dir.h"

namespace camstick::io {
namespace {

using ::testing::HasSubstr;

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  } catch (const std::exception& e) {
    return std::string("not an InputError: ") + e.what();
  }
  return "no error";
}

TEST(YamlStrictness, DuplicateKeysNameTheSecondOccurrence) {
  EXPECT_THAT(error_of([] { YamlMap::parse("a: 1\nb: 2\na: 3\n", "f.yaml"); }),
              HasSubstr("f.yaml:3: duplicate key 'a' (expected each key once)"));
  EXPECT_THAT(error_of([] { YamlMap::parse("top:\n  x: 1\n  x: 1\n", "f.yaml").map("top"); }),
              HasSubstr("f.yaml:3: duplicate key 'top.x'"));
}

// yaml-cpp's Load keeps the first document and drops the rest without a word; a second
// document is refused, naming its line, and a first "---", directives and "..." at the
// end are one document. Inputs that hang yaml-cpp's LoadAll (a lone ",") come back.
TEST(YamlStrictness, ASecondDocumentIsRefusedAtItsLine) {
  EXPECT_THAT(error_of([] { YamlMap::parse("a: 1\n---\nb: 2\n", "f.yaml"); }),
              HasSubstr("f.yaml:2: a second YAML document (expected one document)"));
  EXPECT_THAT(error_of([] { YamlMap::parse("---\na: 1\n--- \nb: 2\n", "f.yaml"); }), HasSubstr("f.yaml:3: a second"));
  EXPECT_THAT(error_of([] { YamlMap::parse("a: 1\n...\nb: 2\n", "f.yaml"); }), HasSubstr("f.yaml:3: a second"));
  EXPECT_THAT(error_of([] { YamlMap::parse("--- a: 1\r\n---\r\n", "f.yaml"); }), HasSubstr("f.yaml:2: a second"));
  EXPECT_EQ(error_of([] { YamlMap::parse("%YAML 1.2\n---  # one\na: 1\nb: '---'\nc: |\n  --- not a marker\n...\n",
                                         "f.yaml"); }),
            "no error");
  EXPECT_EQ(error_of([] { YamlMap::parse("# comment\n\n---\na: 1\n", "f.yaml"); }), "no error");
  EXPECT_THAT(error_of([] { YamlMap::parse(",", "f.yaml"); }), HasSubstr("f.yaml:"));
}

TEST(YamlStrictness, ListAsKeyIsAnInputError) {
  EXPECT_THAT(error_of([] { YamlMap::parse("[a, b]: 3\n", "f.yaml"); }),
              HasSubstr("f.yaml:1: a key of the document is a list (expected a plain name as key)"));
  // The same in a scenario: exit 2 territory, never a yaml-cpp exception.
  const std::string scenario = testing::scenario_text("paper_square.yaml") + "[a, b]: 3\n";
  EXPECT_THAT(error_of([&] { sim::parse_scenario(scenario, "s.yaml"); }), HasSubstr("s.yaml:"));
  EXPECT_THAT(error_of([&] { sim::parse_scenario(scenario, "s.yaml"); }), HasSubstr("is a list"));
}

TEST(YamlStrictness, NonScalarsWhereScalarsAreExpected) {
  EXPECT_THAT(error_of([] { YamlMap::parse("n: [1, 2]\n", "f.yaml").number("n"); }),
              HasSubstr("f.yaml:1: key 'n' is not a scalar (expected a number)"));
  EXPECT_THAT(error_of([] { YamlMap::parse("n: {a: 1}\n", "f.yaml").integer("n"); }),
              HasSubstr("f.yaml:1: key 'n' is not a scalar (expected an integer)"));
  EXPECT_THAT(error_of([] { YamlMap::parse("n: [1]\n", "f.yaml").boolean("n"); }),
              HasSubstr("f.yaml:1: key 'n' is not a scalar (expected true or false)"));
}

TEST(YamlStrictness, CalibrationFileRefusesUnknownDuplicateAndNonScalarKeys) {
  const testing::TempDir dir;
  const auto path = dir.path() / "handeye.yaml";
  CalibrationFile c;
  write_calibration(path, c);
  const std::string good = read_file(path);
  write_file_atomically(path, good + "T_H1_c: {t: [0, 0, 0], q_xyzw: [0, 0, 0, 1]}\n");
  EXPECT_THAT(error_of([&] { read_calibration(path); }), HasSubstr("unknown key 'T_H1_c' (expected one of: T_H1_C, "
                                                                   "T_H2_C, T_W_B, covariance_H1_C"));
  write_file_atomically(path, good + "T_H2_C: {t: [0, 0, 0], q_xyzw: [0, 0, 0, 1]}\n");
  EXPECT_THAT(error_of([&] { read_calibration(path); }), HasSubstr("duplicate key 'T_H2_C'"));
  write_file_atomically(
      path, "T_H1_C: {t: [0, [0], 0], q_xyzw: [0, 0, 0, 1]}\nT_H2_C: {t: [0, 0, 0], q_xyzw: [0, 0, 0, 1]}\n");
  EXPECT_THAT(error_of([&] { read_calibration(path); }), HasSubstr("handeye.yaml:1: key 'T_H1_C.t'"));
  write_file_atomically(
      path,
      "T_H1_C: {t: [0, 0, 0], q_xyzw: [0, 0, 0, 1]}\nT_H2_C: {t: [0, 0, 0], q_xyzw: [0, 0, 0, 1]}\nmethod: [a]\n");
  EXPECT_THAT(error_of([&] { read_calibration(path); }), HasSubstr("handeye.yaml:3: key 'method' is not a scalar"));
}

TEST(YamlStrictness, FusionUnknownKeyListsEveryKey) {
  const auto error = error_of([] {
    YamlMap top = YamlMap::parse("fusion:\n  timeout_s: 0.1\n  eskf_gate: 3\n", "f.yaml");
    fusion::read_fusion_options(top.raw("fusion"), "f.yaml");
  });
  EXPECT_THAT(error, HasSubstr("f.yaml:3: unknown key 'fusion.eskf_gate'"));
  // Sections that the file does not have are listed too.
  for (const char* key : {"controller_noise", "initial_sigma", "paper_ukf", "eskf", "timeout_s", "history_size"}) {
    EXPECT_THAT(error, HasSubstr(key));
  }
  const auto non_scalar = error_of([] {
    YamlMap top = YamlMap::parse("fusion:\n  timeout_s: [0.1]\n", "f.yaml");
    fusion::read_fusion_options(top.raw("fusion"), "f.yaml");
  });
  EXPECT_THAT(non_scalar, HasSubstr("f.yaml:2: key 'fusion.timeout_s' is not a scalar (expected a number)"));
}

// A fusion section only `fuse` read used to pass `simulate`: it is read with the scenario.
TEST(YamlStrictness, EmbeddedSectionsAreValidatedWhenLoaded) {
  const std::string text =
      testing::replaced(testing::scenario_text("paper_square.yaml"), "timeout_s: 0.1", "timeout: 0.1");
  EXPECT_THAT(error_of([&] { sim::parse_scenario(text, "s.yaml"); }), HasSubstr("s.yaml:"));
  EXPECT_THAT(error_of([&] { sim::parse_scenario(text, "s.yaml"); }), HasSubstr("unknown key 'fusion.timeout'"));
}

}  // namespace
}  // namespace camstick::io
