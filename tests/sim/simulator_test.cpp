#include "sim/simulator.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>

#include "core/geometry/se3.h"
#include "core/io/atomic_file.h"
#include "core/io/dataset_io.h"
#include "tests/support/scenario_text.h"
#include "tests/support/temp_dir.h"

namespace camstick::sim {
namespace {

Scenario short_scenario(const std::string& file, double duration_s) {
  std::string text = testing::scenario_text(file);
  Scenario s = parse_scenario(text, file);
  for (double& d : s.durations_s) d = duration_s;
  return s;
}

std::map<std::string, std::string> read_tree(const std::filesystem::path& root) {
  std::map<std::string, std::string> files;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(root)) {
    if (entry.is_regular_file()) files[entry.path().lexically_relative(root).string()] = io::read_file(entry.path());
  }
  return files;
}

TEST(Simulator, SameSeedGivesAByteIdenticalDatasetDirectory) {
  testing::TempDir dir;
  const Scenario s = short_scenario("paper_handeye.yaml", 8.0);
  write_dataset(simulate(s, 1), s, dir.path() / "a");
  write_dataset(simulate(s, 1), s, dir.path() / "b");
  const auto a = read_tree(dir.path() / "a"), b = read_tree(dir.path() / "b");
  EXPECT_EQ(a.size(), 12u);  // dataset.yaml, 2 tracking, 1 vision, images.csv, 7 truth
  EXPECT_TRUE(a == b) << "two runs with one seed differ";
  Scenario other = s;
  other.seed += 1;
  write_dataset(simulate(other, 1), other, dir.path() / "c");
  EXPECT_NE(read_tree(dir.path() / "c").at("tracking/controller_1.tum"), a.at("tracking/controller_1.tum"));
}

TEST(Simulator, WrittenDatasetLoadsBack) {
  testing::TempDir dir;
  const Scenario s = short_scenario("paper_handeye.yaml", 5.0);
  const SimulatedDataset d = simulate(s, 1);
  write_dataset(d, s, dir.path());
  const Dataset back = io::load_dataset(dir.path());
  EXPECT_EQ(back.controller_1.size(), d.measured.controller_1.size());
  EXPECT_EQ(back.target_in_camera.size(), d.measured.target_in_camera.size());
  EXPECT_EQ(back.images.size(), d.measured.images.size());
  ASSERT_TRUE(back.truth && back.metadata.camera);
  EXPECT_LT((back.truth->T_H1_C.matrix() - d.T_H1_C.matrix()).norm(), 1e-14);
  EXPECT_EQ(back.metadata.camera->width_px, 1600);
  EXPECT_EQ(back.metadata.tracking_hz, 250.0);
}

TEST(Simulator, PaperNoiseHasTheStatedSigmaPerAxisInTheBodyFrame) {
  const Scenario s = short_scenario("paper_square.yaml", 40.0);  // 10001 samples per controller
  const SimulatedDataset d = simulate(s, 1);
  ASSERT_EQ(d.measured.controller_1.size(), d.truth_controller_1.size());
  std::vector<Vector6d> errors;
  for (size_t k = 0; k < d.truth_controller_1.size(); ++k) {
    errors.push_back(se3::log(d.truth_controller_1[k].pose.inverse() * d.measured.controller_1[k].pose));
  }
  Vector6d mean = Vector6d::Zero(), var = Vector6d::Zero();
  for (const auto& e : errors) mean += e;
  mean /= errors.size();
  for (const auto& e : errors) var += (e - mean).cwiseAbs2();
  var /= errors.size() - 1;
  const double n = errors.size();
  // Standard error of a sample std is sigma / sqrt(2n) (1.1 % here); of a mean sigma/sqrt(n).
  // log() of a 0.1 deg rotation differs from rho by O(phi rho), far below these.
  for (int k = 0; k < 6; ++k) {
    const double sigma = k < 3 ? 0.001 : 0.1 * M_PI / 180.0;
    EXPECT_NEAR(std::sqrt(var[k]), sigma, 4.0 * sigma / std::sqrt(2.0 * n)) << "axis " << k;
    EXPECT_NEAR(mean[k], 0.0, 4.0 * sigma / std::sqrt(n)) << "axis " << k;
  }
  // Independent streams: the two controllers' noise is uncorrelated.
  double correlation = 0.0;
  for (size_t k = 0; k < d.truth_controller_2.size(); ++k) {
    const Vector6d e2 = se3::log(d.truth_controller_2[k].pose.inverse() * d.measured.controller_2[k].pose);
    correlation += errors[k][0] * e2[0];
  }
  correlation /= n * 1e-6;
  EXPECT_LT(std::abs(correlation), 4.0 / std::sqrt(n));
}

TEST(Simulator, TruthIsConsistentWithTheStickGeometry) {
  const Scenario s = short_scenario("paper_square.yaml", 3.0);
  const SimulatedDataset d = simulate(s, 1);
  for (size_t k = 0; k < d.truth_camera.size(); k += 50) {
    const Pose T_W_C_via_1 = d.truth_controller_1[k].pose * d.T_H1_C;
    const Pose T_W_C_via_2 = d.truth_controller_2[k].pose * d.T_H2_C;
    EXPECT_LT((T_W_C_via_1.matrix() - d.truth_camera[k].pose.matrix()).norm(), 1e-12);
    EXPECT_LT((T_W_C_via_2.matrix() - d.truth_camera[k].pose.matrix()).norm(), 1e-12);
  }
  // Image stamps at 7.7 Hz inside the tracking span, with the truth at each.
  EXPECT_EQ(d.measured.images.size(), d.truth_camera_at_images.size());
  for (size_t i = 1; i < d.measured.images.size(); ++i) {
    EXPECT_NEAR(d.measured.images[i].t_s - d.measured.images[i - 1].t_s, 1.0 / 7.7, 1e-12);
  }
}

TEST(Simulator, NoNoiseProfileMeasuresTheTruth) {
  Scenario s = parse_scenario(
      testing::replaced(testing::scenario_text("paper_handeye.yaml"),
                        "tracker_noise:\n  profile: paper\n  translation_sigma_m: 0.001\n  rotation_sigma_deg: 0.1",
                        "tracker_noise:\n  profile: none"),
      "none.yaml");
  s.durations_s[0] = 2.0;
  const SimulatedDataset d = simulate(s, 1);
  for (size_t k = 0; k < d.truth_controller_2.size(); ++k) {
    EXPECT_EQ(d.measured.controller_2[k].pose.matrix(), d.truth_controller_2[k].pose.matrix());
  }
}

TEST(Simulator, ImageTimeOffsetShiftsTheStampsNotTheExposures) {
  Scenario s = short_scenario("paper_handeye.yaml", 3.0);
  const SimulatedDataset without = simulate(s, 1);
  s.rates.camera_time_offset_s = 0.004;
  const SimulatedDataset with = simulate(s, 1);
  ASSERT_EQ(with.measured.images.size(), without.measured.images.size());
  for (size_t i = 0; i < with.measured.images.size(); ++i) {
    EXPECT_NEAR(with.measured.images[i].t_s - without.measured.images[i].t_s, 0.004, 1e-12);
    EXPECT_EQ(with.truth_camera_at_images[i].pose.matrix(), without.truth_camera_at_images[i].pose.matrix());
  }
}

// The IMUs draw from streams of their own: a scenario with and without its imu: section
// gives the same controller samples, images and target observations.
TEST(Simulator, TheImuSectionChangesNoOtherSample) {
  std::string text = camstick::testing::scenario_text("paper_square.yaml");
  text = camstick::testing::replaced(text, "durations_s: [112, 124, 131, 138, 119]", "durations_s: [5]");
  text = camstick::testing::replaced(text, "count: 5", "count: 1");
  const Scenario with_imu = parse_scenario(text, "paper_square.yaml");
  const Scenario without =
      parse_scenario(camstick::testing::replaced(text, "imu:\n  devices: [1, 2]\n", ""), "paper_square.yaml");
  const SimulatedDataset a = simulate(with_imu, 1), b = simulate(without, 1);
  ASSERT_EQ(a.measured.imu.size(), 2u);
  EXPECT_TRUE(b.measured.imu.empty());
  ASSERT_EQ(a.measured.controller_1.size(), b.measured.controller_1.size());
  for (size_t k = 0; k < a.measured.controller_1.size(); ++k) {
    EXPECT_TRUE(a.measured.controller_1[k].pose.isApprox(b.measured.controller_1[k].pose, 0.0)) << k;
    EXPECT_TRUE(a.measured.controller_2[k].pose.isApprox(b.measured.controller_2[k].pose, 0.0)) << k;
  }
  ASSERT_EQ(a.measured.images.size(), b.measured.images.size());
  for (size_t k = 0; k < a.measured.images.size(); ++k) EXPECT_EQ(a.measured.images[k].t_s, b.measured.images[k].t_s);
}

TEST(Simulator, SkippingTheImuStreamsChangesNoOtherSample) {
  std::string text = camstick::testing::scenario_text("paper_square.yaml");
  text = camstick::testing::replaced(text, "durations_s: [112, 124, 131, 138, 119]", "durations_s: [5]");
  text = camstick::testing::replaced(text, "count: 5", "count: 1");
  const Scenario scenario = parse_scenario(text, "paper_square.yaml");
  const SimulatedDataset a = simulate(scenario, 1), b = simulate(scenario, 1, ImuStreams::kSkip);
  ASSERT_EQ(a.measured.imu.size(), 2u);
  EXPECT_TRUE(b.measured.imu.empty());
  EXPECT_EQ(a.measured.pose_stream().size(), b.measured.pose_stream().size());
  const std::vector<PoseSample> delivered_a = a.delivered_samples(), delivered_b = b.delivered_samples();
  ASSERT_EQ(delivered_a.size(), delivered_b.size());
  for (size_t k = 0; k < delivered_a.size(); ++k) {
    EXPECT_EQ(delivered_a[k].t_s, delivered_b[k].t_s) << k;
    EXPECT_TRUE(delivered_a[k].T_W_H.isApprox(delivered_b[k].T_W_H, 0.0)) << k;
  }
  ASSERT_EQ(a.measured.target_in_camera.size(), b.measured.target_in_camera.size());
  for (size_t k = 0; k < a.measured.target_in_camera.size(); ++k) {
    EXPECT_EQ(a.measured.target_in_camera[k].t_s, b.measured.target_in_camera[k].t_s) << k;
    EXPECT_TRUE(a.measured.target_in_camera[k].pose.isApprox(b.measured.target_in_camera[k].pose, 0.0)) << k;
  }
}

// E6 draws the images of an offset variant of a dataset without simulating it again: that
// holds only if image_times() gives simulate()'s images exactly and the offset changes
// nothing else. A large jitter makes stamps swap, so the not-increasing ones are left out.
TEST(Simulator, ImageTimesMatchSimulatesImagesAndTheCameraOffsetMovesOnlyThem) {
  std::string text = camstick::testing::scenario_text("paper_square.yaml");
  text = camstick::testing::replaced(text, "durations_s: [112, 124, 131, 138, 119]", "durations_s: [20]");
  text = camstick::testing::replaced(text, "count: 5", "count: 1");
  text = camstick::testing::replaced(text, "camera_hz: 7.7", "camera_hz: 7.7\n  camera_jitter_s: 0.08");
  const Scenario plain = parse_scenario(text, "paper_square.yaml");
  Scenario shifted = plain;
  shifted.rates.camera_time_offset_s = 0.013;
  const SimulatedDataset a = simulate(plain, 1, ImuStreams::kSkip), b = simulate(shifted, 1, ImuStreams::kSkip);
  long not_increasing = 0;
  const std::vector<ImageTime> times = image_times(shifted, 1, &not_increasing);
  EXPECT_GT(not_increasing, 0);  // the jitter did swap stamps
  EXPECT_EQ(b.not_delivered.at("image_stamp_not_increasing"), not_increasing);
  ASSERT_EQ(times.size(), b.measured.images.size());
  const auto motion = make_motion(shifted, b.seed);
  for (size_t k = 0; k < times.size(); ++k) {
    EXPECT_EQ(times[k].stamp_s, b.measured.images[k].t_s) << k;
    EXPECT_EQ(times[k].stamp_s, times[k].exposure_s + 0.013) << k;
    EXPECT_EQ(fmt::format("{:06d}.png", times[k].frame), b.measured.images[k].file) << k;
    EXPECT_TRUE(
        (motion->T_W_S(times[k].exposure_s) * shifted.stick.T_S_C).isApprox(b.truth_camera_at_images[k].pose, 0.0))
        << k;
  }
  const std::vector<PoseSample> delivered_a = a.delivered_samples(), delivered_b = b.delivered_samples();
  ASSERT_EQ(delivered_a.size(), delivered_b.size());
  for (size_t k = 0; k < delivered_a.size(); ++k) {
    EXPECT_EQ(delivered_a[k].t_s, delivered_b[k].t_s) << k;
    EXPECT_TRUE(delivered_a[k].T_W_H.isApprox(delivered_b[k].T_W_H, 0.0)) << k;
  }
}

TEST(Simulator, DeliveredSamplesAreThePoseStreamOrTheTrackersOwnWithCovariances) {
  // The paper profile gives no covariance: nothing is kept twice, and the delivered
  // samples are the pose stream. The lighthouse profile gives one with every pose: they
  // are kept, in the pose stream's order and with its poses.
  std::string text = camstick::testing::scenario_text("paper_square.yaml");
  text = camstick::testing::replaced(text, "durations_s: [112, 124, 131, 138, 119]", "durations_s: [3]");
  text = camstick::testing::replaced(text, "count: 5", "count: 1");
  const SimulatedDataset paper = simulate(parse_scenario(text, "paper_square.yaml"), 1, ImuStreams::kSkip);
  EXPECT_TRUE(paper.delivered.empty());
  const std::vector<PoseSample> stream = paper.measured.pose_stream(), delivered = paper.delivered_samples();
  ASSERT_EQ(delivered.size(), stream.size());
  ASSERT_GT(stream.size(), 0u);
  for (size_t k = 0; k < stream.size(); ++k) {
    EXPECT_EQ(delivered[k].t_s, stream[k].t_s);
    EXPECT_EQ(delivered[k].device, stream[k].device);
    EXPECT_FALSE(delivered[k].covariance.has_value());
  }
  std::string lighthouse = camstick::testing::scenario_text("lighthouse_square.yaml");
  const Scenario lh = parse_scenario(lighthouse, "lighthouse_square.yaml");
  Scenario short_lh = lh;
  short_lh.durations_s[0] = 3.0;
  const SimulatedDataset d = simulate(short_lh, 1, ImuStreams::kSkip);
  const std::vector<PoseSample> lh_stream = d.measured.pose_stream();
  ASSERT_EQ(d.delivered.size(), lh_stream.size());
  ASSERT_GT(lh_stream.size(), 0u);
  long with_covariance = 0;
  for (size_t k = 0; k < lh_stream.size(); ++k) {
    EXPECT_EQ(d.delivered[k].t_s, lh_stream[k].t_s) << k;
    EXPECT_EQ(d.delivered[k].device, lh_stream[k].device) << k;
    EXPECT_TRUE(d.delivered[k].T_W_H.isApprox(lh_stream[k].T_W_H, 0.0)) << k;
    with_covariance += d.delivered[k].covariance.has_value();
  }
  EXPECT_GT(with_covariance, 0);
}

TEST(Simulator, SimulateImagesDrawsSimulatesImagesBesideAnotherOffsetsTracking) {
  // E6 takes a dataset's tracking and draws only the images again for another stamp
  // offset: they must be what simulate() gives for that offset, observations and
  // not-delivered counts included.
  Scenario shifted = parse_scenario(camstick::testing::scenario_text("paper_handeye.yaml"), "paper_handeye.yaml");
  shifted.durations_s[0] = 20.0;
  shifted.rates.camera_time_offset_s = 0.004;
  const SimulatedDataset whole = simulate(shifted, 1, ImuStreams::kSkip);
  SimulatedDataset images;
  simulate_images(shifted, 1, *make_motion(shifted, whole.seed), images);
  ASSERT_GT(whole.measured.target_in_camera.size(), 50u);
  ASSERT_EQ(images.measured.target_in_camera.size(), whole.measured.target_in_camera.size());
  for (size_t k = 0; k < whole.measured.target_in_camera.size(); ++k) {
    EXPECT_EQ(images.measured.target_in_camera[k].t_s, whole.measured.target_in_camera[k].t_s) << k;
    EXPECT_TRUE(images.measured.target_in_camera[k].pose.isApprox(whole.measured.target_in_camera[k].pose, 0.0)) << k;
  }
  ASSERT_EQ(images.measured.images.size(), whole.measured.images.size());
  for (size_t k = 0; k < whole.measured.images.size(); ++k) {
    EXPECT_EQ(images.measured.images[k].t_s, whole.measured.images[k].t_s) << k;
    EXPECT_EQ(images.measured.images[k].file, whole.measured.images[k].file) << k;
    EXPECT_TRUE(images.truth_camera_at_images[k].pose.isApprox(whole.truth_camera_at_images[k].pose, 0.0)) << k;
    EXPECT_TRUE(images.truth_target_in_camera[k].pose.isApprox(whole.truth_target_in_camera[k].pose, 0.0)) << k;
  }
  for (const auto& [reason, count] : images.not_delivered) EXPECT_EQ(whole.not_delivered.at(reason), count) << reason;
}

}  // namespace
}  // namespace camstick::sim
