// The tf tree against tf2's own BufferCore (ROS 1, an independent implementation) on the
// same transforms: chains of static and dynamic edges, lookups through a common ancestor,
// interpolation between stamps and refusal outside them; the tree's rules (one parent, no
// cycle, static replaced) with their messages; the window that bounds its memory.
#include "drivers/tf/tf_tree.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/errors.h"
#include "tests/drivers/tf/tf_test_support.h"
#include "tests/support/random_poses.h"

namespace camstick::drivers {
namespace {

using ::testing::HasSubstr;
using testing::pose_distance;

constexpr std::int64_t kT0 = 1700000000LL * 1000000000LL;  // a ROS wall-clock stamp (ns)
constexpr std::int64_t kMs = 1000000;

/// Samples of a random walk on edge parent -> child every `period` from `start` for `n`
/// stamps, with a jitter of up to 1 ms (stamps as drivers make them).
std::vector<StampedTransform> walk(const std::string& parent, const std::string& child, std::int64_t start,
                                   std::int64_t period, int n, std::mt19937_64& rng) {
  std::uniform_int_distribution<std::int64_t> jitter(0, kMs);
  std::vector<StampedTransform> out;
  Pose T = testing::random_pose(rng, 1.0);
  for (int i = 0; i < n; ++i) {
    T = testing::walked(T, rng, 0.02, 0.2);
    out.push_back({start + i * period + jitter(rng), parent, child, T});
  }
  return out;
}

// Rounding: both sides interpolate the same doubles (lerp, slerp; tf2 in its own
// quaternion arithmetic), so they agree to a few ulps of the 1 m / 1 rad values composed
// over at most four edges: 1e-12 leaves three orders of magnitude.
constexpr double kAgreement = 1e-12;

TEST(TfTree, ComposesAndInterpolatesAsTf2BufferCore) {
  std::mt19937_64 rng(20240611);
  TfTree tree;
  tf2::BufferCore buffer = testing::tf2_buffer();
  const std::vector<StampedTransform> statics = {{0, "world", "odom", testing::random_pose(rng)},
                                                 {0, "/base_footprint", "base_link", testing::random_pose(rng)},
                                                 {0, "arm", "arm_mount", testing::random_pose(rng)}};
  for (const StampedTransform& s : statics) {
    tree.add_static(s);
    buffer.setTransform(testing::tf_msg(s), "test", true);
  }
  std::vector<StampedTransform> dynamic;
  for (const auto& edge : {walk("odom", "base_footprint", kT0, 20 * kMs, 100, rng),   // 50 Hz, 2 s
                           walk("odom", "arm", kT0 + 300 * kMs, 33 * kMs, 40, rng),    // 30 Hz, 1.3 s
                           walk("arm_mount", "tool", kT0 + 100 * kMs, 10 * kMs, 150, rng)}) {
    dynamic.insert(dynamic.end(), edge.begin(), edge.end());
  }
  std::shuffle(dynamic.begin(), dynamic.end(), rng);  // edges arrive interleaved, some out of order
  for (const StampedTransform& d : dynamic) {
    ASSERT_EQ(tree.add_dynamic(d), TfAdded::kInserted);
    buffer.setTransform(testing::tf_msg(d), "test", false);
  }
  const std::vector<std::pair<std::string, std::string>> pairs = {
      {"world", "base_link"}, {"world", "tool"}, {"base_link", "tool"}, {"tool", "world"}, {"arm", "arm_mount"}};
  std::uniform_int_distribution<std::int64_t> stamp(kT0 - 100 * kMs, kT0 + 2100 * kMs);
  int ok = 0, refused = 0;
  for (int i = 0; i < 3000; ++i) {
    const auto& [target, source] = pairs[static_cast<size_t>(i) % pairs.size()];
    // Every third lookup at a sample's own stamp: exact stamps take no interpolation.
    const std::int64_t t = i % 3 == 0 ? dynamic[static_cast<size_t>(i) % dynamic.size()].stamp_ns : stamp(rng);
    const TfLookup mine = tree.lookup(target, source, t);
    const std::optional<Pose> theirs = testing::tf2_lookup(buffer, target, source, t);
    ASSERT_EQ(mine.ok(), theirs.has_value()) << target << " <- " << source << " at " << t << ": "
                                             << to_string(mine.status) << " " << mine.edge;
    if (!mine.ok()) {
      ++refused;
      EXPECT_THAT(mine.status, ::testing::AnyOf(TfStatus::kBeforeFirstStamp, TfStatus::kAfterLastStamp));
      continue;
    }
    ++ok;
    EXPECT_LT(pose_distance(mine.T, *theirs), kAgreement) << target << " <- " << source << " at " << t;
  }
  // Both branches ran many times (the stamps reach 0.1 s beyond every edge).
  EXPECT_GT(ok, 1000);
  EXPECT_GT(refused, 300);
}

TEST(TfTree, ASingleEdgeIsReturnedExactly) {
  std::mt19937_64 rng(3);
  TfTree tree;
  const StampedTransform s{kT0, "world", "controller_1", testing::random_pose(rng)};
  tree.add_dynamic(s);
  const TfLookup l = tree.lookup("world", "controller_1", kT0);
  ASSERT_TRUE(l.ok());
  EXPECT_EQ(l.T.matrix(), s.T_parent_child.matrix());  // bit for bit: no product with an identity
}

TEST(TfTree, ALaterStaticReplacesTheEarlierForAllTime) {
  std::mt19937_64 rng(4);
  TfTree tree;
  const Pose first = testing::random_pose(rng), second = testing::random_pose(rng);
  tree.add_static({kT0, "world", "odom", first});
  tree.add_static({kT0 + 5000 * kMs, "world", "odom", second});
  const TfLookup early = tree.lookup("world", "odom", kT0 - 1000 * kMs);
  ASSERT_TRUE(early.ok());
  EXPECT_EQ(early.T.matrix(), second.matrix());
}

TEST(TfTree, ATreeHasOneParentPerFrameAndNoCycle) {
  TfTree tree;
  tree.add_static({0, "world", "odom", Pose::Identity()});
  tree.add_dynamic({kT0, "odom", "base", Pose::Identity()});
  const auto message = [&](auto&& add) -> std::string {
    try {
      add();
    } catch (const InputError& e) {
      return e.what();
    }
    return "accepted";
  };
  EXPECT_EQ(message([&] { tree.add_dynamic({kT0, "map", "base", Pose::Identity()}); }),
            "frame 'base' has two parents, 'odom' and 'map' (on /tf; expected one parent per frame, as in tf's tree)");
  EXPECT_EQ(message([&] { tree.add_static({0, "odom", "base", Pose::Identity()}); }),
            "frame 'base' is on /tf (parent 'odom') and on /tf_static (parent 'odom'; expected each frame's edge on "
            "one of /tf and /tf_static)");
  EXPECT_EQ(message([&] { tree.add_static({0, "base", "world", Pose::Identity()}); }),
            "/tf_static transform base -> world closes a cycle (base <- odom <- world; expected a tree)");
  EXPECT_EQ(message([&] { tree.add_static({0, "base", "/base", Pose::Identity()}); }),
            "/tf_static transform base -> base: a frame cannot be its own parent");
  Pose nan = Pose::Identity();
  nan.translation().x() = std::nan("");
  EXPECT_THAT(message([&] { tree.add_dynamic({kT0, "odom", "wheel", nan}); }),
              HasSubstr("/tf transform odom -> wheel is not a finite rigid transform"));
  EXPECT_EQ(tree.add_dynamic({kT0, "odom", "base", Pose::Identity()}), TfAdded::kRepeatedStamp);
  // The dump names every frame with its parent, and the roots.
  EXPECT_EQ(tree.dump(), "world (root); odom -> base (/tf, 1 sample); world -> odom (/tf_static)");
}

TEST(TfTree, TheWindowBoundsTheSamplesKeptAndSaysWhatItDropped) {
  TfTree::Options o;
  o.window_ns = 1000 * kMs;
  TfTree tree(o);
  tree.add_static({0, "world", "odom", Pose::Identity()});
  // One hour at 100 Hz: the edge never holds more than the window (+ the sample before it).
  std::size_t most = 0;
  for (std::int64_t i = 0; i < 360000; ++i) {
    Pose T = Pose::Identity();
    T.translation().x() = static_cast<double>(i);
    tree.add_dynamic({kT0 + i * 10 * kMs, "odom", "base", T});
    tree.evict("base");
    if (i % 1000 == 0) {
      most = std::max(most, static_cast<std::size_t>((*tree.newest_stamp("base") - *tree.oldest_stamp("base")) /
                                                     (10 * kMs) + 1));
    }
  }
  EXPECT_EQ(most, 101u);  // the samples after the cutoff (1 s at 100 Hz) and the one at it
  EXPECT_EQ(tree.evicted("base"), 360000 - 101);
  const std::int64_t end = kT0 + 359999 * 10 * kMs;
  // Inside the window: interpolated (x is linear in time here: exact to rounding).
  const TfLookup inside = tree.lookup("world", "base", end - 500 * kMs - 5 * kMs);
  ASSERT_TRUE(inside.ok());
  EXPECT_NEAR(inside.T.translation().x(), 359999 - 50 - 0.5, 1e-6);
  // Older than the window: refused, and said so.
  const TfLookup old = tree.lookup("world", "base", end - 3000 * kMs);
  EXPECT_EQ(old.status, TfStatus::kEvicted);
  EXPECT_EQ(old.edge, "odom -> base");
  // A sample older than the window is not taken in.
  EXPECT_EQ(tree.add_dynamic({end - 2000 * kMs, "odom", "base", Pose::Identity()}), TfAdded::kOlderThanWindow);
}

}  // namespace
}  // namespace camstick::drivers
