// The live node's fusion core against `camstick fuse`'s library call on the same samples:
// samples and image stamps in arrival order (images on time, and images arriving late,
// after later samples) must give the offline answers exactly.
#include "drivers/live/live_fusion.h"

#include <gtest/gtest.h>

#include <limits>
#include <map>

#include "core/fusion/dataset_fusion.h"
#include "core/fusion/fusion_yaml.h"
#include "core/geometry/pose_ops.h"
#include "sim/fault_injection.h"
#include "sim/scenario.h"
#include "sim/simulator.h"
#include "tests/drivers/live/live_fusion_support.h"

namespace camstick::drivers {
namespace {

void expect_equal(const std::vector<fusion::CameraEstimate>& a, const std::vector<fusion::CameraEstimate>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (size_t k = 0; k < a.size(); ++k) {
    ASSERT_EQ(a[k].valid, b[k].valid) << k;
    EXPECT_EQ(a[k].status, b[k].status) << k;
    if (!a[k].valid) continue;
    const PoseError e = pose_error(a[k].T_W_C, b[k].T_W_C);
    EXPECT_LE(e.translation_m, 1e-12) << k;
    EXPECT_LE(e.rotation_rad, 1e-12) << k;
    EXPECT_LE((a[k].covariance - b[k].covariance).cwiseAbs().maxCoeff(), 1e-15) << k;
  }
}

/// Plays `stream` into `live`, each image `lag` samples after the last sample stamped
/// before it (0: on time), and finishes; returns the last answer at each sample stamp.
std::vector<fusion::CameraEstimate> play(LiveFusion& live, const std::vector<PoseSample>& stream,
                                         const std::vector<ImageStamp>& images, size_t lag) {
  std::map<double, fusion::CameraEstimate> last_at_stamp;
  size_t next_image = 0;
  std::vector<std::pair<size_t, double>> due;
  for (size_t i = 0; i < stream.size(); ++i) {
    if (const auto e = live.on_sample(stream[i])) last_at_stamp[stream[i].t_s] = *e;
    for (; next_image < images.size() && (i + 1 >= stream.size() || images[next_image].t_s < stream[i + 1].t_s);
         ++next_image) {
      due.push_back({i + lag, images[next_image].t_s});
    }
    for (const auto& [when, t] : due) {
      if (when == i) live.on_image(t);
    }
  }
  for (const auto& [when, t] : due) {
    if (when >= stream.size()) live.on_image(t);
  }
  live.finish();
  std::vector<fusion::CameraEstimate> at_tracking;
  for (const auto& [t, e] : last_at_stamp) at_tracking.push_back(e);
  return at_tracking;
}

class LiveFusionTest : public ::testing::TestWithParam<size_t> {};

TEST_P(LiveFusionTest, AnswersEqualTheOfflineFusion) {
  sim::Scenario scenario = sim::load_scenario(std::string(CAMSTICK_SOURCE_DIR) + "/scenarios/paper_square.yaml");
  scenario.durations_s[0] = 6.0;
  const sim::SimulatedDataset simulated = sim::simulate(scenario, 1);
  Dataset dataset = simulated.measured;
  // Both controllers gone for 0.3 s: timed-out answers are part of the comparison.
  std::vector<PoseSample> stream = dataset.pose_stream();
  sim::inject_dropout(stream, 0, 3.0, 3.3);
  dataset.controller_1.clear();
  dataset.controller_2.clear();
  for (const PoseSample& s : stream)
    (s.device == 1 ? dataset.controller_1 : dataset.controller_2).push_back({s.t_s, s.T_W_H});

  const auto [config, calibration, offline] = testing::live_fusion_case(scenario, simulated, dataset, "eskf");

  LiveFusion live(config, calibration);
  const std::vector<fusion::CameraEstimate> at_tracking = play(live, stream, dataset.images, GetParam());
  expect_equal(at_tracking, offline.at_tracking);
  expect_equal(live.image_estimates(), offline.at_images);
  long invalid = 0;
  for (const auto& e : offline.at_images) invalid += e.valid ? 0 : 1;
  EXPECT_GE(invalid, 1);  // the outage was seen by an image
  // The incremental files hold the same rows as `fuse` writes.
  EXPECT_EQ(LiveFusion::csv_header() + live.take_csv_rows(),
            fusion::format_groundtruth_csv(dataset.images, offline.at_images));
}

// lag 0: images on time (answered at the next sample); 40: images 40 samples (80 ms)
// late, answered from the kept past states.
INSTANTIATE_TEST_SUITE_P(Lags, LiveFusionTest, ::testing::Values(size_t{0}, size_t{40}));

// An IMU-aided filter live: the controllers' IMU samples interleaved with the poses in
// the order offline fusion merges them (an IMU sample before a pose at the same stamp),
// images on time: the node's core gives `fuse --filter FILTER`'s answers exactly.
void expect_offline_answers_with_imu(const std::string& scenario_file, const std::string& filter) {
  sim::Scenario scenario = sim::load_scenario(std::string(CAMSTICK_SOURCE_DIR) + "/scenarios/" + scenario_file);
  scenario.durations_s[0] = 6.0;
  const sim::SimulatedDataset simulated = sim::simulate(scenario, 1);
  const Dataset& dataset = simulated.measured;
  ASSERT_FALSE(dataset.imu.empty()) << scenario_file << " simulates the controllers' IMUs";
  const auto [config, calibration, offline] = testing::live_fusion_case(scenario, simulated, dataset, filter);

  LiveFusion live(config, calibration);
  const std::vector<PoseSample> stream = dataset.pose_stream();
  const std::vector<ImuSample> imu = dataset.imu_stream();
  std::map<double, fusion::CameraEstimate> last_at_stamp;
  size_t next_imu = 0, next_image = 0;
  const auto images_before = [&](double t_s) {
    for (; next_image < dataset.images.size() && dataset.images[next_image].t_s < t_s; ++next_image) {
      live.on_image(dataset.images[next_image].t_s);
    }
  };
  long imu_used = 0;
  for (const PoseSample& sample : stream) {
    for (; next_imu < imu.size() && imu[next_imu].t_s <= sample.t_s; ++next_imu) {
      images_before(imu[next_imu].t_s);
      imu_used += live.on_imu(imu[next_imu]);
    }
    images_before(sample.t_s);
    if (const auto e = live.on_sample(sample)) last_at_stamp[sample.t_s] = *e;
  }
  for (; next_imu < imu.size(); ++next_imu) {
    images_before(imu[next_imu].t_s);
    imu_used += live.on_imu(imu[next_imu]);
  }
  images_before(1e300);
  live.finish();
  // It combines both controllers' 1000 Hz IMUs; every sample it did not use is counted.
  EXPECT_GT(imu_used, 5000) << filter;
  EXPECT_EQ(live.imu_received(), static_cast<long>(imu.size())) << filter;
  EXPECT_EQ(live.imu_not_used(), live.imu_received() - imu_used) << filter;
  std::vector<fusion::CameraEstimate> at_tracking;
  for (const auto& [t, e] : last_at_stamp) at_tracking.push_back(e);
  expect_equal(at_tracking, offline.at_tracking);
  expect_equal(live.image_estimates(), offline.at_images);
}

TEST(LiveFusion, ImuSamplesGiveTheOfflineImuEskfAnswers) {
  expect_offline_answers_with_imu("paper_square.yaml", "imu-eskf");
}

// imu-eskf-gm on the fitted vive-real tracker (its correlated error as states).
TEST(LiveFusion, ImuSamplesGiveTheOfflineImuEskfGmAnswers) {
  expect_offline_answers_with_imu("vive_real_square.yaml", "imu-eskf-gm");
}

// Samples the content check refuses, stamped ahead (1 s, 0.5 s, 40 ms) as a broken
// source may send them, arrive between the valid ones, images on time: they carry no time
// (sample_check.h), so every answer is `fuse`'s on the stream without them, and each is
// counted. (A node that let them move its clock answered the images of the next second at
// once, from a past state, and published nothing at the valid samples' stamps.)
TEST(LiveFusion, RefusedSamplesStampedAheadChangeNoAnswer) {
  sim::Scenario scenario = sim::load_scenario(std::string(CAMSTICK_SOURCE_DIR) + "/scenarios/paper_square.yaml");
  scenario.durations_s[0] = 6.0;
  const sim::SimulatedDataset simulated = sim::simulate(scenario, 1, sim::ImuStreams::kSkip);
  const Dataset& dataset = simulated.measured;
  const auto [config, calibration, offline] = testing::live_fusion_case(scenario, simulated, dataset, "eskf");
  const std::vector<PoseSample> stream = dataset.pose_stream();
  std::map<size_t, PoseSample> refused_after;
  const auto refuse = [&](double where, double ahead_s, auto&& spoil) {
    const size_t k = static_cast<size_t>(where * static_cast<double>(stream.size()));
    PoseSample bad = stream[k];
    bad.t_s += ahead_s;
    spoil(bad);
    refused_after[k] = bad;
  };
  refuse(0.25, 1.0, [](PoseSample& p) { p.valid = false; });
  refuse(0.5, 0.5, [](PoseSample& p) { p.device = 3; });
  refuse(0.75, 0.04, [](PoseSample& p) { p.T_W_H.translation().x() = std::numeric_limits<double>::quiet_NaN(); });

  LiveFusion live(config, calibration);
  std::map<double, fusion::CameraEstimate> last_at_stamp;
  size_t next_image = 0;
  for (size_t i = 0; i < stream.size(); ++i) {
    if (const auto e = live.on_sample(stream[i])) last_at_stamp[stream[i].t_s] = *e;
    if (const auto it = refused_after.find(i); it != refused_after.end()) {
      EXPECT_FALSE(live.on_sample(it->second).has_value()) << "refused sample after " << i;
    }
    for (; next_image < dataset.images.size() &&
           (i + 1 >= stream.size() || dataset.images[next_image].t_s < stream[i + 1].t_s);
         ++next_image) {
      live.on_image(dataset.images[next_image].t_s);
    }
  }
  live.finish();
  std::vector<fusion::CameraEstimate> at_tracking;
  for (const auto& [t, e] : last_at_stamp) at_tracking.push_back(e);
  expect_equal(at_tracking, offline.at_tracking);
  expect_equal(live.image_estimates(), offline.at_images);
  const fusion::FusionCounters& c = live.counters();
  EXPECT_EQ(c.received, offline.counters.received + 3);
  EXPECT_EQ(c[fusion::Rejection::kFlaggedInvalid], offline.counters[fusion::Rejection::kFlaggedInvalid] + 1);
  EXPECT_EQ(c[fusion::Rejection::kUnknownDevice], offline.counters[fusion::Rejection::kUnknownDevice] + 1);
  EXPECT_EQ(c[fusion::Rejection::kNonFinite], offline.counters[fusion::Rejection::kNonFinite] + 1);
  EXPECT_EQ(c.total_rejected(), offline.counters.total_rejected() + 3);
}

// eskf-gm live (the tracker's correlated error as states, on the fitted vive-real
// tracker), images on time and 40 samples late: `fuse --filter eskf-gm`'s answers.
TEST(LiveFusion, EskfGmGivesTheOfflineAnswers) {
  sim::Scenario scenario = sim::load_scenario(std::string(CAMSTICK_SOURCE_DIR) + "/scenarios/vive_real_square.yaml");
  scenario.durations_s[0] = 6.0;
  const sim::SimulatedDataset simulated = sim::simulate(scenario, 1, sim::ImuStreams::kSkip);
  const Dataset& dataset = simulated.measured;
  const auto [config, calibration, offline] = testing::live_fusion_case(scenario, simulated, dataset, "eskf-gm");
  const std::vector<PoseSample> stream = dataset.pose_stream();
  for (const size_t lag : {size_t{0}, size_t{40}}) {
    LiveFusion live(config, calibration);
    const std::vector<fusion::CameraEstimate> at_tracking = play(live, stream, dataset.images, lag);
    expect_equal(at_tracking, offline.at_tracking);
    expect_equal(live.image_estimates(), offline.at_images);
    EXPECT_EQ(live.counters().accepted, offline.counters.accepted) << "lag " << lag;
  }
}

TEST(LiveFusion, WithoutCalibrationCountsButFusesNothing) {
  LiveFusion live(NodeConfig{}, std::nullopt);
  EXPECT_FALSE(live.on_sample({0.0, 1, Pose::Identity(), std::nullopt, true}).has_value());
  live.on_image(0.1);
  live.on_image(0.1);  // not after the previous image: refused, counted
  live.finish();
  EXPECT_FALSE(live.fusing());
  EXPECT_EQ(live.samples_received(1), 1);
  EXPECT_EQ(live.images_received(), 2);
  EXPECT_EQ(live.images_refused(), 1);
  ASSERT_EQ(live.image_estimates().size(), 1u);
  EXPECT_FALSE(live.image_estimates()[0].valid);
}

}  // namespace
}  // namespace camstick::drivers
