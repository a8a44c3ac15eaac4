// Rosbags as ROS systems record them, through the real librosbag: a tracker below a tf
// chain (odom -> base_footprint on /tf, base_footprint -> base_link and world -> odom on
// /tf_static) imports with the poses tf2's BufferCore computes from the same messages;
// a bag without a path names the frames; damaged bytes anywhere give either an error or
// only checked samples (never a NaN), and a NaN written by a driver is refused and
// counted.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <rosbag/bag.h>
#include <sensor_msgs/CameraInfo.h>
#include <tf2_msgs/TFMessage.h>

#include <cstring>
#include <fstream>

#include "core/errors.h"
#include "core/io/atomic_file.h"
#include "core/io/dataset_io.h"
#include "drivers/ros1/bag.h"
#include "tests/drivers/tf/tf_test_support.h"
#include "tests/support/random_poses.h"
#include "tests/support/temp_dir.h"

namespace camstick::drivers {
namespace {

using ::testing::HasSubstr;
using camstick::testing::TempDir;
using testing::pose_distance;

constexpr std::int64_t kT0 = 1700000000LL * 1000000000LL + 250000000LL;
constexpr std::int64_t kMs = 1000000;

geometry_msgs::TransformStamped transform(std::int64_t ns, const std::string& parent, const std::string& child,
                                          const Pose& T) {
  return testing::tf_msg({ns, parent, child, T});
}

/// The bag of a mobile base with a tracker on it and a second, hand-held tracker:
/// /tf_static once at the start (world -> odom, base_footprint -> base_link), /tf with
/// odom -> base_footprint at 50 Hz and world -> controller_2 at 100 Hz for 3 s, and the
/// camera's CameraInfo at 10 Hz. All messages also go into `buffer`.
void write_chain_bag(const std::filesystem::path& path, tf2::BufferCore& buffer, int* footprint_samples) {
  std::mt19937_64 rng(27);
  rosbag::Bag bag(path.string(), rosbag::bagmode::Write);
  tf2_msgs::TFMessage statics;
  statics.transforms = {transform(kT0, "world", "odom", testing::random_pose(rng)),
                        transform(kT0, "base_footprint", "base_link", testing::random_pose(rng, 0.4))};
  bag.write("/tf_static", time_from_ns(kT0), statics);
  for (const auto& t : statics.transforms) buffer.setTransform(t, "bag", true);
  Pose F = testing::random_pose(rng), C = testing::random_pose(rng);
  *footprint_samples = 0;
  for (std::int64_t ms = 0; ms < 3000; ms += 10) {
    const std::int64_t ns = kT0 + ms * kMs + 1234;
    tf2_msgs::TFMessage tf;
    C = testing::walked(C, rng, 0.005, 0.03);
    tf.transforms.push_back(transform(ns, "world", "controller_2", C));
    if (ms % 20 == 0) {
      F = testing::walked(F, rng, 0.005, 0.03);
      tf.transforms.push_back(transform(ns + 77, "/odom", "base_footprint", F));
      ++*footprint_samples;
    }
    for (const auto& t : tf.transforms) buffer.setTransform(t, "bag", false);
    bag.write("/tf", time_from_ns(ns), tf);
    if (ms % 100 == 0) {
      sensor_msgs::CameraInfo info;
      info.header.stamp = time_from_ns(ns + 5 * kMs);
      bag.write("/camera/camera_info", info.header.stamp, info);
    }
  }
}

BagTopics chain_topics() {
  BagTopics topics;
  topics.controller_frames = {"base_link", "controller_2"};
  return topics;
}

TEST(RosBagTf, ATrackerBelowATfChainGetsThePosesTf2Computes) {
  TempDir tmp;
  tf2::BufferCore buffer = testing::tf2_buffer();
  int footprint_samples = 0;
  write_chain_bag(tmp.path() / "chain.bag", buffer, &footprint_samples);
  BagImportSummary summary;
  const Dataset d = read_bag(tmp.path() / "chain.bag", chain_topics(), summary);
  EXPECT_EQ(summary.tf_paths[0], "world -> odom -> base_footprint -> base_link");
  EXPECT_EQ(summary.tf_paths[1], "world -> controller_2");
  ASSERT_EQ(static_cast<int>(d.controller_1.size()), footprint_samples);
  EXPECT_EQ(d.controller_2.size(), 300u);
  EXPECT_TRUE(summary.tf_rejected[0].empty());
  EXPECT_TRUE(summary.rejected.empty());
  const auto check = [&](const Trajectory& poses, const std::string& frame, double tolerance) {
    for (const StampedPose& s : poses) {
      const std::int64_t ns = summary.time_origin_ns + std::llround(s.t_s * 1e9);
      const std::optional<Pose> expected = testing::tf2_lookup(buffer, "world", frame, ns);
      ASSERT_TRUE(expected) << frame << " at " << ns;
      ASSERT_LT(pose_distance(s.pose, *expected), tolerance) << frame << " at " << ns;
    }
  };
  // In memory: the same composition to rounding.
  check(d.controller_1, "base_link", 1e-12);
  check(d.controller_2, "controller_2", 1e-12);
  // Through the dataset's files (17 significant digits) as `camstick import` writes them.
  import_bag(tmp.path() / "chain.bag", tmp.path() / "ds", chain_topics());
  const Dataset written = io::load_dataset(tmp.path() / "ds");
  check(written.controller_1, "base_link", 1e-9);
  EXPECT_THAT(written.metadata.provenance.at("controllers"),
              HasSubstr("world -> odom -> base_footprint -> base_link"));
}

TEST(RosBagTf, ATrackerWithoutAPathNamesTheFramesAndTheirParents) {
  TempDir tmp;
  tf2::BufferCore buffer = testing::tf2_buffer();
  int n = 0;
  write_chain_bag(tmp.path() / "chain.bag", buffer, &n);
  BagTopics topics = chain_topics();
  topics.world_frame = "map";
  BagImportSummary summary;
  try {
    read_bag(tmp.path() / "chain.bag", topics, summary);
    FAIL() << "imported without a path";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("chain.bag: no tf path from 'map' to 'base_link' (no frame 'map' on /tf or "
                                    "/tf_static); no tf path from 'map' to 'controller_2' (no frame 'map' on /tf or "
                                    "/tf_static) (frames seen: world (root); odom -> base_footprint (/tf, 150 "
                                    "samples); base_footprint -> base_link (/tf_static); world -> controller_2 (/tf, "
                                    "300 samples); world -> odom (/tf_static))"));
  }
}

/// A small bag: 20 TFMessages of both controllers, as vive_ros records them.
std::string small_bag(const std::filesystem::path& path, std::vector<double>* first_x = nullptr) {
  {
    rosbag::Bag bag(path.string(), rosbag::bagmode::Write);
    for (int i = 0; i < 20; ++i) {
      tf2_msgs::TFMessage tf;
      for (int k = 1; k <= 2; ++k) {
        Pose T = Pose::Identity();
        T.translation() = Eigen::Vector3d(0.1 * i + 0.0123 * k, 0.5, 1.5);
        tf.transforms.push_back(transform(kT0 + i * 4 * kMs, "world", "controller_" + std::to_string(k), T));
        if (first_x && i == 7 && k == 1) first_x->push_back(T.translation().x());
      }
      bag.write("/tf", time_from_ns(kT0 + i * 4 * kMs), tf);
    }
  }
  return io::read_file(path);
}

// A driver that lost tracking (or a damaged byte) writes NaN: the sample is refused and
// counted by topic and reason, the rest imports.
TEST(RosBagValues, ANanTranslationIsRefusedAndCounted) {
  TempDir tmp;
  std::vector<double> x;
  std::string bytes = small_bag(tmp.path() / "good.bag", &x);
  double value = x.at(0);
  char pattern[8];
  std::memcpy(pattern, &value, 8);
  const std::size_t at = bytes.find(std::string(pattern, 8));
  ASSERT_NE(at, std::string::npos);
  const std::string nan(16, '\xff');  // 16 bytes of 0xff: x and y become NaN
  bytes.replace(at, 16, nan);
  io::write_file_atomically(tmp.path() / "nan.bag", bytes);
  BagImportSummary summary;
  const Dataset d = read_bag(tmp.path() / "nan.bag", BagTopics{}, summary);
  EXPECT_EQ(d.controller_1.size(), 19u);
  EXPECT_EQ(d.controller_2.size(), 20u);
  EXPECT_EQ(summary.rejected,
            (std::map<std::string, long>{{"/tf world -> controller_1: non-finite translation", 1}}));
}

// 16 bytes of 0xff at positions all over a bag (every 5th byte, every 101st inside the
// message definitions' text, which is most of a small bag): each import either fails
// with an InputError naming the bag, or gives only finite rigid poses, no more than the
// bag held.
TEST(RosBagValues, SixteenBytesOf0xffAnywhereGiveAnErrorOrOnlyCheckedSamples) {
  TempDir tmp;
  const std::string good = small_bag(tmp.path() / "good.bag");
  long errors = 0, imports = 0, refused_total = 0;
  const auto in_definition = [&](std::size_t at) {
    for (std::size_t from = good.find("message_definition="); from != std::string::npos;
         from = good.find("message_definition=", from + 1)) {
      if (at >= from && at < good.find("topic=", from)) return true;
    }
    return false;
  };
  for (std::size_t at = 0; at + 16 <= good.size(); at += in_definition(at) ? 101 : 5) {
    std::string bytes = good;
    bytes.replace(at, 16, std::string(16, '\xff'));
    const auto path = tmp.path() / "damaged.bag";
    std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;  // no fsync: thousands of files
    BagImportSummary summary;
    try {
      const Dataset d = read_bag(path, BagTopics{}, summary);
      ++imports;
      long refused = 0;
      for (const auto& [reason, n] : summary.rejected) refused += n;
      refused_total += refused;
      for (const Trajectory* t : {&d.controller_1, &d.controller_2}) {
        for (const StampedPose& s : *t) {
          ASSERT_TRUE(s.pose.matrix().allFinite()) << "at byte " << at;
          ASSERT_TRUE(std::isfinite(s.t_s)) << "at byte " << at;
          const Eigen::Matrix3d R = s.pose.linear();
          ASSERT_LT((R.transpose() * R - Eigen::Matrix3d::Identity()).norm(), 1e-9) << "at byte " << at;
        }
      }
      // Every transform of the 20 messages is imported, refused, repeated, or its message
      // lost with the damaged record (the damaged message then has fewer transforms).
      ASSERT_LE(static_cast<long>(d.controller_1.size() + d.controller_2.size()) + refused, 40) << "at byte " << at;
    } catch (const InputError& e) {
      ++errors;
      ASSERT_THAT(e.what(), HasSubstr("damaged.bag")) << "at byte " << at;
    }
  }
  EXPECT_GT(errors, 0);
  EXPECT_GT(imports, 0);
  EXPECT_GT(refused_total, 0);
}

// A message whose string length is damaged cannot be decoded: bad input naming the
// message and its topic.
TEST(RosBagValues, AMessageThatCannotBeDecodedNamesItsTopic) {
  TempDir tmp;
  std::string bytes = small_bag(tmp.path() / "good.bag");
  // The first transform's child frame "controller_1" and its 4-byte length before it.
  const std::size_t at = bytes.find(std::string("\x0c\0\0\0", 4) + "controller_1");
  ASSERT_NE(at, std::string::npos);
  bytes.replace(at, 4, std::string("\xff\xff\xff\x0f", 4));
  io::write_file_atomically(tmp.path() / "string.bag", bytes);
  BagImportSummary summary;
  try {
    read_bag(tmp.path() / "string.bag", BagTopics{}, summary);
    FAIL() << "a damaged string was read";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("string.bag"));
    EXPECT_THAT(e.what(), HasSubstr("on /tf"));
    EXPECT_THAT(e.what(), HasSubstr("tf2_msgs/TFMessage"));
  }
}

}  // namespace
}  // namespace camstick::drivers
