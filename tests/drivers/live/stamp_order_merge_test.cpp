// The live node's merge of its connections against the order in which `camstick fuse`
// reads the same samples (offline_fusion.h: poses in their order, each IMU sample before
// the first pose stamped at or after it), for arrivals interleaved at random as separate
// TCP connections deliver them, and the node's fusion core behind it against fuse.
#include "drivers/live/stamp_order_merge.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <tuple>

#include "core/fusion/dataset_fusion.h"
#include "core/fusion/fusion_yaml.h"
#include "core/geometry/pose_ops.h"
#include "drivers/live/live_fusion.h"
#include "sim/scenario.h"
#include "sim/simulator.h"
#include "tests/drivers/live/live_fusion_support.h"

namespace camstick::drivers {
namespace {

using Item = StampOrderMerge::Item;
/// (kind 0 IMU / 1 pose, device, stamp): what identifies an item in a sequence.
using Tag = std::tuple<int, int, double>;

Tag tag(const StampOrderMerge::Released& released) {
  const Item& item = released.item;
  if (const auto* p = std::get_if<PoseSample>(&item)) return {1, p->device, p->t_s};
  const ImuSample& i = std::get<ImuSample>(item);
  return {0, i.device, i.t_s};
}

/// The order fuse reads a pose stream and the IMU samples in.
std::vector<Tag> offline_order(const std::vector<PoseSample>& poses, const std::vector<ImuSample>& imu) {
  std::vector<Tag> out;
  size_t next = 0;
  for (const PoseSample& p : poses) {
    for (; next < imu.size() && imu[next].t_s <= p.t_s; ++next) out.push_back(tag({imu[next], 0.0}));
    out.push_back(tag({p, 0.0}));
  }
  for (; next < imu.size(); ++next) out.push_back(tag({imu[next], 0.0}));
  return out;
}

struct Arrival {
  double wall_s;
  int stream;
  Item item;
};

/// Each item sent at its stamp and delivered after a random delay up to `max_delay_s`,
/// each stream in its own order (a connection keeps the order it was given); stream 0
/// carries the poses (one /tf connection), stream d the IMU of device d.
std::vector<Arrival> arrivals(const std::vector<PoseSample>& poses, const std::vector<ImuSample>& imu,
                              double max_delay_s, unsigned seed) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> delay(0.0, max_delay_s);
  std::vector<Arrival> out;
  std::vector<double> last(3, -1e300);
  const auto add = [&](int stream, double t_s, const Item& item) {
    last[stream] = std::max(last[stream], t_s + delay(random));
    out.push_back({last[stream], stream, item});
  };
  for (const PoseSample& p : poses) add(0, p.t_s, p);
  for (const ImuSample& i : imu) add(i.device, i.t_s, i);
  std::stable_sort(out.begin(), out.end(), [](const Arrival& a, const Arrival& b) { return a.wall_s < b.wall_s; });
  return out;
}

sim::SimulatedDataset short_square(double duration_s) {
  sim::Scenario scenario = sim::load_scenario(std::string(CAMSTICK_SOURCE_DIR) + "/scenarios/paper_square.yaml");
  scenario.durations_s[0] = duration_s;
  return sim::simulate(scenario, 1);
}

TEST(StampOrderMerge, AnyInterleavingOfTheConnectionsGivesFusesOrder) {
  const sim::SimulatedDataset d = short_square(3.0);
  const std::vector<PoseSample> poses = d.measured.pose_stream();
  const std::vector<ImuSample> imu = d.measured.imu_stream();
  ASSERT_FALSE(imu.empty());
  const std::vector<Tag> expected = offline_order(poses, imu);
  for (unsigned seed = 1; seed <= 5; ++seed) {
    // Delays up to 3 ms: a pose (4 ms apart) often arrives before the IMU samples stamped
    // before it, and IMU samples of both devices overtake each other.
    StampOrderMerge merge(1, 2, 0.05);
    std::vector<Tag> released;
    for (const Arrival& a : arrivals(poses, imu, 0.003, seed)) {
      merge.push(a.stream, a.item, a.wall_s);
      for (const auto& r : merge.release(a.wall_s)) released.push_back(tag(r));
    }
    for (const auto& r : merge.release_all()) released.push_back(tag(r));
    EXPECT_EQ(merge.timed_out(), 0) << "seed " << seed;
    EXPECT_EQ(merge.misordered(), 0) << "seed " << seed;
    ASSERT_EQ(released.size(), expected.size());
    EXPECT_TRUE(released == expected) << "seed " << seed;
  }
}

// The node's core behind the merge: poses, both IMUs and the image stamps arriving
// interleaved at random give `fuse --filter imu-eskf`'s answers exactly.
TEST(StampOrderMerge, LiveFusionBehindItGivesTheOfflineImuEskfAnswers) {
  const sim::SimulatedDataset d = short_square(4.0);
  // 500 past states: images arriving after later samples are answered from the past.
  const auto [config, calibration, offline] = testing::live_fusion_case(
      sim::load_scenario(std::string(CAMSTICK_SOURCE_DIR) + "/scenarios/paper_square.yaml"), d, d.measured, "imu-eskf");

  LiveFusion live(config, calibration);
  StampOrderMerge merge(1, 2, 0.05);
  const auto feed = [&](const std::vector<StampOrderMerge::Released>& items) {
    for (const auto& released : items) {
      if (const auto* p = std::get_if<PoseSample>(&released.item)) live.on_sample(*p);
      else live.on_imu(std::get<ImuSample>(released.item));
    }
  };
  std::vector<Arrival> in = arrivals(d.measured.pose_stream(), d.measured.imu_stream(), 0.003, 7);
  size_t next_image = 0;
  for (const Arrival& a : in) {
    // The camera's stamps on a connection of their own, 2 ms after the exposure.
    for (; next_image < d.measured.images.size() && d.measured.images[next_image].t_s + 0.002 <= a.wall_s;
         ++next_image) {
      live.on_image(d.measured.images[next_image].t_s);
    }
    merge.push(a.stream, a.item, a.wall_s);
    feed(merge.release(a.wall_s));
  }
  feed(merge.release_all());
  for (; next_image < d.measured.images.size(); ++next_image) live.on_image(d.measured.images[next_image].t_s);
  live.finish();
  EXPECT_EQ(merge.timed_out(), 0);
  ASSERT_EQ(live.image_estimates().size(), offline.at_images.size());
  long valid = 0;
  for (size_t k = 0; k < offline.at_images.size(); ++k) {
    const fusion::CameraEstimate& a = live.image_estimates()[k];
    const fusion::CameraEstimate& b = offline.at_images[k];
    ASSERT_EQ(a.valid, b.valid) << k;
    if (!a.valid) continue;
    ++valid;
    const PoseError e = pose_error(a.T_W_C, b.T_W_C);
    EXPECT_LE(e.translation_m, 1e-12) << k;
    EXPECT_LE(e.rotation_rad, 1e-12) << k;
  }
  EXPECT_GT(valid, 20);
}

// Arrival order without the merge: the same interleaving fed straight through does not
// reproduce fuse's order, which is why the node merges.
TEST(StampOrderMerge, WithoutItTheArrivalOrderDiffersFromFuses) {
  const sim::SimulatedDataset d = short_square(3.0);
  const std::vector<PoseSample> poses = d.measured.pose_stream();
  const std::vector<ImuSample> imu = d.measured.imu_stream();
  std::vector<Tag> arrived;
  for (const Arrival& a : arrivals(poses, imu, 0.003, 1)) arrived.push_back(tag({a.item, a.wall_s}));
  EXPECT_FALSE(arrived == offline_order(poses, imu));
}

PoseSample pose(double t, int device = 1) { return {t, device, Pose::Identity(), std::nullopt, true}; }
ImuSample imu_at(double t, int device = 1) {
  ImuSample s;
  s.t_s = t;
  s.device = device;
  return s;
}

TEST(StampOrderMerge, ASilentStreamHoldsNothingBackOnceMaxWaitHasPassed) {
  StampOrderMerge merge(1, 1, 0.02);
  merge.push(1, imu_at(0.000), 0.000);
  merge.push(0, pose(0.000), 0.0001);
  ASSERT_EQ(merge.release(0.0001).size(), 2u);
  // The IMU stops; a pose stamped after its last sample waits for it...
  merge.push(0, pose(0.004), 0.004);
  EXPECT_TRUE(merge.release(0.010).empty());
  EXPECT_EQ(merge.held(), 1u);
  // ...until the IMU has been silent for max_wait_s: from then on poses pass at once.
  EXPECT_EQ(merge.release(0.020).size(), 1u);
  merge.push(0, pose(0.008), 0.021);
  EXPECT_EQ(merge.release(0.021).size(), 1u);
  EXPECT_EQ(merge.timed_out(), 0);
  EXPECT_EQ(merge.misordered(), 0);
  // The IMU comes back with a sample stamped before the poses released meanwhile: fuse
  // reads it before them, the merge could not, and says so.
  merge.push(1, imu_at(0.006), 0.022);
  EXPECT_EQ(merge.release(0.022).size(), 1u);
  EXPECT_EQ(merge.misordered(), 1);
}

TEST(StampOrderMerge, AnItemThatWaitedMaxWaitGoesOutAndIsCounted) {
  // The IMU keeps arriving but 50 ms behind the poses: a pose cannot know that nothing
  // older will come, waits max_wait_s, and goes out counted.
  StampOrderMerge merge(1, 1, 0.02);
  merge.push(1, imu_at(0.000), 0.000);
  merge.push(0, pose(0.100), 0.100);
  merge.push(1, imu_at(0.050), 0.110);
  const std::vector<StampOrderMerge::Released> early = merge.release(0.110);
  ASSERT_EQ(early.size(), 2u);  // the IMU samples go first, the pose still waits
  EXPECT_EQ(std::get<0>(tag(early[0])), 0);
  EXPECT_EQ(std::get<0>(tag(early[1])), 0);
  EXPECT_EQ(merge.release(0.121).size(), 1u);
  EXPECT_EQ(merge.timed_out(), 1);
}

TEST(StampOrderMerge, AReorderedPoseGoesOutWhereFuseReadsIt) {
  // fuse reads poses in arrival order: a pose older than the one before it comes right
  // after that one, before the IMU samples stamped after it.
  StampOrderMerge merge(1, 1, 0.05);
  std::vector<Tag> out;
  const auto take = [&](double now) {
    for (const auto& r : merge.release(now)) out.push_back(tag(r));
  };
  merge.push(1, imu_at(0.004), 0.0040);
  merge.push(0, pose(0.004), 0.0041);
  take(0.0041);
  merge.push(1, imu_at(0.005), 0.0050);
  merge.push(0, pose(0.002), 0.0051);  // late
  take(0.0051);
  merge.push(0, pose(0.008), 0.0080);
  merge.push(1, imu_at(0.008), 0.0081);
  take(0.0081);
  const std::vector<Tag> expected = {{0, 1, 0.004}, {1, 1, 0.004}, {1, 1, 0.002},
                                     {0, 1, 0.005}, {0, 1, 0.008}, {1, 1, 0.008}};
  EXPECT_EQ(out, expected);
  EXPECT_EQ(merge.misordered(), 0);  // the late pose is where fuse reads it
  const std::vector<Tag> offline =
      offline_order({pose(0.004), pose(0.002), pose(0.008)}, {imu_at(0.004), imu_at(0.005), imu_at(0.008)});
  EXPECT_EQ(offline, expected);
}

TEST(StampOrderMerge, OneStreamPassesEverythingThroughAtOnce) {
  StampOrderMerge merge(1, 0, 0.05);
  merge.push(0, pose(0.0), 0.0);
  merge.push(0, pose(0.004, 2), 0.0);
  EXPECT_EQ(merge.release(0.0).size(), 2u);
  EXPECT_EQ(merge.held(), 0u);
}

TEST(StampOrderMerge, RefusesANonsenseLayout) {
  EXPECT_THROW(StampOrderMerge(0, 1, 0.05), std::invalid_argument);
  EXPECT_THROW(StampOrderMerge(1, 1, 0.0), std::invalid_argument);
  StampOrderMerge merge(1, 1, 0.05);
  EXPECT_THROW(merge.push(2, pose(0.0), 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace camstick::drivers
