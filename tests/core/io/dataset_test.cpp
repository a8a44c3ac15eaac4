#include "core/io/dataset_io.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/errors.h"
#include "core/io/atomic_file.h"
#include "core/io/calibration_file.h"
#include "core/io/tum.h"
#include "tests/support/random_poses.h"
#include "tests/support/temp_dir.h"

namespace camstick {
namespace {

using ::testing::HasSubstr;

TEST(ImagesCsv, RoundTripAndStrictness) {
  const std::vector<ImageStamp> images = {{0.1, "000000.png"}, {0.23, "000001.png"}};
  const auto back = io::parse_images_csv(io::format_images_csv(images), "images.csv");
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[1].file, "000001.png");
  EXPECT_NEAR(back[1].t_s, 0.23, 1e-12);
  EXPECT_THROW(io::parse_images_csv("t,file\n", "images.csv"), InputError);
  try {
    io::parse_images_csv("timestamp_s,file\n0.2,a.png\n0.1,b.png\n", "images.csv");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("images.csv:3: timestamp 0.100000000 after 0.200000000"));
  }
}

TEST(Dataset, PoseStreamMergesBothControllersInTimeOrder) {
  Dataset d;
  d.controller_1 = {{0.0, Pose::Identity()}, {0.2, Pose::Identity()}};
  d.controller_2 = {{0.0, Pose::Identity()}, {0.1, Pose::Identity()}, {0.3, Pose::Identity()}};
  const auto stream = d.pose_stream();
  ASSERT_EQ(stream.size(), 5u);
  const std::vector<std::pair<double, int>> expected = {{0.0, 1}, {0.0, 2}, {0.1, 2}, {0.2, 1}, {0.3, 2}};
  for (size_t i = 0; i < stream.size(); ++i) {
    EXPECT_EQ(stream[i].t_s, expected[i].first);
    EXPECT_EQ(stream[i].device, expected[i].second);
  }
}

TEST(Dataset, MissingTrackingFileIsNamed) {
  testing::TempDir dir;
  io::write_file_atomically(dir.path() / "dataset.yaml", "source: recording\n");
  io::write_tum(dir.path() / "tracking/controller_1.tum", {{0.0, Pose::Identity()}});
  try {
    io::load_dataset(dir.path());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("tracking/controller_2.tum: cannot open"));
  }
  EXPECT_THROW(io::load_dataset(dir.path() / "nope"), InputError);
}

TEST(DatasetMetadata, RoundTripsEveryField) {
  DatasetMetadata m;
  m.source = "simulation";
  m.camstick_version = "1.2.3";
  m.tracking_hz = 250.0;
  m.camera_hz = 7.5;
  SimulationInfo s;
  s.scenario_name = "square";
  s.dataset_index = 3;
  s.dataset_seed = 18446744073709551615ULL;  // the full 64-bit range survives
  s.not_delivered = {{"dropout", 4}};
  m.simulation = s;
  m.provenance = {{"input", "run.rec"}};
  EmbeddedScenario e;
  e.text = "name: square\nseed: 1\n";
  m.scenario = e;
  const DatasetMetadata back = io::parse_metadata(io::format_metadata(m), "dataset.yaml");
  EXPECT_EQ(back.source, "simulation");
  EXPECT_EQ(back.tracking_hz, 250.0);
  EXPECT_EQ(back.camera_hz, 7.5);
  ASSERT_TRUE(back.simulation && back.scenario);
  EXPECT_EQ(back.simulation->dataset_seed, s.dataset_seed);
  EXPECT_EQ(back.simulation->dataset_index, 3);
  EXPECT_EQ(back.simulation->not_delivered, s.not_delivered);
  EXPECT_EQ(back.provenance, m.provenance);
  EXPECT_EQ(back.scenario->text, e.text);
  EXPECT_EQ(back.scenario->section("name").Scalar(), "square");
}

TEST(DatasetMetadata, ErrorsInTheEmbeddedScenarioNameDatasetYamlLines) {
  // Line 5 of dataset.yaml is the scenario's malformed line: the error says so.
  const std::string text = "source: simulation\nrates: {tracking_hz: 250}\nscenario: |\n  name: x\n  seed: [1\n";
  try {
    io::parse_metadata(text, "d/dataset.yaml");
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("d/dataset.yaml:"));
    EXPECT_THAT(e.what(), HasSubstr("malformed YAML"));
  }
  const std::string fusion = "source: simulation\nscenario: |\n  name: x\n  fusion:\n    filter: 3\n";
  const DatasetMetadata m = io::parse_metadata(fusion, "d/dataset.yaml");
  EXPECT_EQ(m.scenario->section("fusion")["filter"].Mark().line + 1, 5);
  EXPECT_THROW(io::parse_metadata("source: simulation\nscenario: [1, 2]\n", "d/dataset.yaml"), InputError);
  EXPECT_THROW(io::parse_metadata("source: x\nsurprise: 1\n", "d/dataset.yaml"), InputError);
}

TEST(Dataset, TruthWithOnlySomeFilesLoads) {
  testing::TempDir dir;
  Dataset d;
  d.controller_1 = {{0.0, Pose::Identity()}};
  d.controller_2 = {{0.0, Pose::Identity()}};
  DatasetTruth truth;
  truth.camera = {{0.0, Pose::Identity()}, {0.1, Pose::Identity()}};
  d.truth = truth;
  io::write_dataset(d, dir.path(), "test");
  const Dataset back = io::load_dataset(dir.path());
  ASSERT_TRUE(back.truth);
  EXPECT_EQ(back.truth->camera.size(), 2u);
  EXPECT_TRUE(back.truth->controller_1.empty());
  EXPECT_FALSE(back.truth->has_handeye);
  EXPECT_FALSE(back.truth->has_target);
  // The true T_W_B lives in truth/handeye.yaml beside X_1 and X_2 (docs/dataset_format.md).
  std::mt19937_64 rng(5);
  truth.T_H1_C = testing::random_pose(rng);
  truth.T_H2_C = testing::random_pose(rng);
  truth.T_W_B = testing::random_pose(rng);
  truth.has_handeye = truth.has_target = true;
  d.truth = truth;
  io::write_dataset(d, dir.path(), "test");
  std::filesystem::remove(dir.path() / "truth/target.yaml");
  const Dataset full = io::load_dataset(dir.path());
  ASSERT_TRUE(full.truth->has_target);
  EXPECT_LT((full.truth->T_W_B.matrix() - truth.T_W_B.matrix()).norm(), 1e-14);
  EXPECT_TRUE(io::read_calibration(dir.path() / "truth/handeye.yaml").T_W_B.has_value());
}

TEST(CalibrationFile, RoundTrip) {
  testing::TempDir dir;
  std::mt19937_64 rng(41);
  CalibrationFile c;
  c.T_H1_C = testing::random_pose(rng);
  c.T_H2_C = testing::random_pose(rng);
  c.T_W_B = testing::random_pose(rng);
  Matrix6d cov = Matrix6d::Random();
  c.covariance_H1_C = cov * cov.transpose();
  c.samples_used = 1000;
  c.samples_rejected = 7;
  c.rejection_reasons = {{"small_rotation", 5}, {"tracking_gap", 2}};
  c.method = "tsai+combination";
  io::write_calibration(dir.path() / "handeye.yaml", c);
  const CalibrationFile back = io::read_calibration(dir.path() / "handeye.yaml");
  EXPECT_LT((back.T_H1_C.matrix() - c.T_H1_C.matrix()).norm(), 1e-14);
  EXPECT_LT((back.T_H2_C.matrix() - c.T_H2_C.matrix()).norm(), 1e-14);
  ASSERT_TRUE(back.T_W_B.has_value());
  ASSERT_TRUE(back.covariance_H1_C.has_value());
  EXPECT_LT((*back.covariance_H1_C - *c.covariance_H1_C).norm(), 1e-14);
  EXPECT_FALSE(back.covariance_H2_C.has_value());
  EXPECT_EQ(back.samples_used, 1000);
  EXPECT_EQ(back.rejection_reasons, c.rejection_reasons);
  EXPECT_EQ(back.method, c.method);
  EXPECT_FALSE(back.covariance_W_B || back.camera_time_offset_s || back.camera_time_offset_variance_s2);
}

// What `refine` adds: T_W_B's covariance and the camera time offset with its variance;
// each needs the quantity it belongs to.
TEST(CalibrationFile, TheTargetCovarianceAndTheTimeOffsetRoundTrip) {
  testing::TempDir dir;
  std::mt19937_64 rng(43);
  CalibrationFile c;
  c.T_W_B = testing::random_pose(rng);
  Matrix6d cov = Matrix6d::Random();
  c.covariance_W_B = cov * cov.transpose();
  c.camera_time_offset_s = 0.0131;
  c.camera_time_offset_variance_s2 = 4e-6;
  const auto path = dir.path() / "refined.yaml";
  io::write_calibration(path, c);
  const CalibrationFile back = io::read_calibration(path);
  ASSERT_TRUE(back.covariance_W_B && back.camera_time_offset_s && back.camera_time_offset_variance_s2);
  EXPECT_LT((*back.covariance_W_B - *c.covariance_W_B).norm(), 1e-14);
  EXPECT_EQ(*back.camera_time_offset_s, 0.0131);
  EXPECT_EQ(*back.camera_time_offset_variance_s2, 4e-6);
  const std::string text = io::read_file(path);
  const auto refused = [&](const std::string& content) {
    io::write_file_atomically(path, content);
    try {
      io::read_calibration(path);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  const std::string poses =
      "T_H1_C: {t: [0, 0, 0], q_xyzw: [0, 0, 0, 1]}\nT_H2_C: {t: [0, 0, 0], q_xyzw: [0, 0, 0, 1]}\n";
  std::string identity = "[1";
  for (int i = 1; i < 36; ++i) identity += i % 7 == 0 ? ", 1" : ", 0";
  identity += "]";
  EXPECT_THAT(refused(poses + "covariance_W_B: " + identity + "\n"),
              HasSubstr("'covariance_W_B' is given without T_W_B"));
  EXPECT_THAT(refused(poses + "camera_time_offset_variance_s2: 1e-6\n"),
              HasSubstr("'camera_time_offset_variance_s2' is given without camera_time_offset_s"));
  EXPECT_THAT(refused(poses + "camera_time_offset_s: 2.0\n"), HasSubstr("camera_time_offset_s"));
  EXPECT_TRUE(refused(text).empty());
}

}  // namespace
}  // namespace camstick
