// Tracker poses composed from a stream of tf transforms: a tracker below a static edge
// gets the stamps of the dynamic edge above it, composed as Eigen composes the chain
// directly; a second dynamic edge is interpolated as tf2's BufferCore does, and outside
// its stamps the samples are counted, never extrapolated; streaming with a window gives
// the result of the whole recording in memory; memory stays within the window over an
// hour; a missing path names the frames seen and their parents.
#include "drivers/tf/tf_tracker_stream.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>

#include "core/errors.h"
#include "tests/drivers/tf/tf_test_support.h"
#include "tests/support/random_poses.h"

namespace camstick::drivers {
namespace {

using ::testing::HasSubstr;
using testing::pose_distance;

constexpr std::int64_t kT0 = 1700000000LL * 1000000000LL;
constexpr std::int64_t kMs = 1000000;

TfTrackerStream::Options options(const std::vector<std::string>& trackers, std::int64_t window_ns) {
  TfTrackerStream::Options o;
  o.target_frame = "world";
  o.tracker_frames = trackers;
  o.window_ns = window_ns;
  return o;
}

/// A message of the recording: a transform on /tf or /tf_static, in arrival order.
struct Message {
  StampedTransform transform;
  bool is_static = false;
};

std::vector<TrackerPose> run(TfTrackerStream& stream, const std::vector<Message>& messages) {
  std::vector<TrackerPose> out;
  for (const Message& m : messages) {
    if (m.is_static) stream.add_static(m.transform);
    else stream.add_dynamic(m.transform);
    for (const TrackerPose& p : stream.take_ready()) out.push_back(p);
  }
  stream.finish();
  for (const TrackerPose& p : stream.take_ready()) out.push_back(p);
  return out;
}

// The chain of a mobile base as ROS drivers publish it: world -> odom (static), odom ->
// base_footprint (/tf, 50 Hz), base_footprint -> base_link (static); the tracker is
// base_link. A second tracker hangs directly from the world (vive_ros' world -> controller).
TEST(TfTrackerStream, ATrackerBelowAStaticEdgeIsComposedAtTheStampsOfTheDynamicEdgeAbove) {
  std::mt19937_64 rng(11);
  const Pose T_world_odom = testing::random_pose(rng), T_footprint_link = testing::random_pose(rng, 0.3);
  std::vector<Message> messages = {{{0, "world", "odom", T_world_odom}, true},
                                   {{0, "base_footprint", "base_link", T_footprint_link}, true}};
  std::vector<std::pair<std::int64_t, Pose>> odom_footprint, world_controller;
  Pose T = testing::random_pose(rng), C = testing::random_pose(rng);
  for (int i = 0; i < 200; ++i) {
    T = testing::walked(T, rng, 0.01, 0.05);
    C = testing::walked(C, rng, 0.01, 0.05);
    odom_footprint.push_back({kT0 + i * 20 * kMs + 137, T});
    world_controller.push_back({kT0 + i * 4 * kMs + 11, C});
    messages.push_back({{odom_footprint.back().first, "odom", "base_footprint", T}, false});
    messages.push_back({{world_controller.back().first, "world", "controller_2", C}, false});
  }
  TfTrackerStream stream(options({"base_link", "controller_2"}, 10000 * kMs));
  const std::vector<TrackerPose> poses = run(stream, messages);
  EXPECT_EQ(stream.path_text(0), "world -> odom -> base_footprint -> base_link");
  EXPECT_EQ(stream.driving_edge(0), "odom -> base_footprint");
  EXPECT_EQ(stream.driving_edge(1), "world -> controller_2");
  std::vector<TrackerPose> link, controller;
  for (const TrackerPose& p : poses) (p.tracker == 0 ? link : controller).push_back(p);
  ASSERT_EQ(link.size(), odom_footprint.size());
  ASSERT_EQ(controller.size(), world_controller.size());
  for (size_t i = 0; i < link.size(); ++i) {
    EXPECT_EQ(link[i].stamp_ns, odom_footprint[i].first);
    // The chain composed directly (T_A_C = T_A_B T_B_C), at the sample's own stamp.
    const Pose expected = T_world_odom * odom_footprint[i].second * T_footprint_link;
    EXPECT_LT(pose_distance(link[i].T_target_tracker, expected), 1e-12) << i;
  }
  for (size_t i = 0; i < controller.size(); ++i) {
    EXPECT_EQ(controller[i].stamp_ns, world_controller[i].first);
    EXPECT_EQ(controller[i].T_target_tracker.matrix(), world_controller[i].second.matrix());  // a direct edge, exact
  }
  EXPECT_TRUE(stream.rejected(0).empty());
  EXPECT_TRUE(stream.rejected(1).empty());
}

// Two dynamic edges: the tracker's own (100 Hz over 2 s) below a moving parent published
// at 30 Hz over only the middle second. Inside it the tracker's pose is interpolated as
// tf2 interpolates; before and after there is no pose, and exactly those samples are
// counted, by reason.
TEST(TfTrackerStream, AnotherDynamicEdgeIsInterpolatedAsTf2DoesAndNeverExtrapolated) {
  std::mt19937_64 rng(12);
  tf2::BufferCore buffer = testing::tf2_buffer();
  std::vector<Message> messages;
  Pose P = testing::random_pose(rng), T = testing::random_pose(rng, 0.5);
  std::vector<std::int64_t> tracker_stamps;
  std::int64_t first_parent = 0, last_parent = 0;
  for (std::int64_t t = kT0; t <= kT0 + 2000 * kMs; t += kMs) {
    const std::int64_t ms = (t - kT0) / kMs;
    if (ms % 10 == 0) {
      T = testing::walked(T, rng, 0.01, 0.1);
      messages.push_back({{t + 3, "rig", "tracker", T}, false});
      tracker_stamps.push_back(t + 3);
    }
    if (ms % 33 == 0 && ms >= 500 && ms <= 1500) {
      P = testing::walked(P, rng, 0.05, 0.3);
      messages.push_back({{t, "world", "rig", P}, false});
      if (first_parent == 0) first_parent = t;
      last_parent = t;
    }
  }
  for (const Message& m : messages) buffer.setTransform(testing::tf_msg(m.transform), "test", false);
  TfTrackerStream stream(options({"tracker"}, 10000 * kMs));
  const std::vector<TrackerPose> poses = run(stream, messages);
  long before = 0, after = 0;
  std::vector<std::int64_t> inside;
  for (std::int64_t t : tracker_stamps) {
    if (t < first_parent) ++before;
    else if (t > last_parent) ++after;
    else inside.push_back(t);
  }
  ASSERT_EQ(poses.size(), inside.size());
  for (size_t i = 0; i < poses.size(); ++i) {
    ASSERT_EQ(poses[i].stamp_ns, inside[i]);
    const std::optional<Pose> tf2_pose = testing::tf2_lookup(buffer, "world", "tracker", inside[i]);
    ASSERT_TRUE(tf2_pose);
    EXPECT_LT(pose_distance(poses[i].T_target_tracker, *tf2_pose), 1e-12) << i;
  }
  const std::map<std::string, long> expected = {{"before the first stamp of world -> rig", before},
                                                {"after the last stamp of world -> rig", after}};
  EXPECT_EQ(stream.rejected(0), expected);
  EXPECT_GT(before, 40);
  EXPECT_GT(after, 40);
}

// Messages arrive as a recorder receives them: each edge in order, edges interleaved
// with up to 200 ms of lag, the /tf_static of the lower edge 1.5 s after the first
// samples. A 5 s window gives the same poses, bit for bit, as the whole recording at once.
TEST(TfTrackerStream, StreamingWithAWindowGivesTheWholeRecordingsResult) {
  std::mt19937_64 rng(13);
  struct Timed {
    std::int64_t arrival;
    Message message;
  };
  std::vector<Timed> timed;
  std::uniform_int_distribution<std::int64_t> lag(0, 200 * kMs);
  std::int64_t parent_arrival = 0;
  Pose P = testing::random_pose(rng), T = testing::random_pose(rng);
  for (std::int64_t ms = 0; ms < 30000; ms += 4) {
    const std::int64_t t = kT0 + ms * kMs;
    T = testing::walked(T, rng, 0.005, 0.02);
    timed.push_back({t, {{t, "odom", "base", T}, false}});
    if (ms % 20 == 0) {
      P = testing::walked(P, rng, 0.005, 0.02);
      // The parent edge's messages arrive late by up to 200 ms, in their publisher's order.
      parent_arrival = std::max(parent_arrival, t + lag(rng));
      timed.push_back({parent_arrival, {{t, "world", "odom", P}, false}});
    }
  }
  timed.push_back({kT0 + 1500 * kMs, {{0, "base", "tracker", testing::random_pose(rng, 0.2)}, true}});
  std::stable_sort(timed.begin(), timed.end(), [](const Timed& a, const Timed& b) { return a.arrival < b.arrival; });
  std::vector<Message> messages;
  for (const Timed& t : timed) messages.push_back(t.message);
  TfTrackerStream streamed(options({"tracker"}, 5000 * kMs));
  TfTrackerStream whole(options({"tracker"}, 0));
  const std::vector<TrackerPose> a = run(streamed, messages), b = run(whole, messages);
  ASSERT_EQ(a.size(), b.size());
  ASSERT_GT(a.size(), 7000u);
  for (size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a[i].stamp_ns, b[i].stamp_ns) << i;
    ASSERT_EQ(a[i].T_target_tracker.matrix(), b[i].T_target_tracker.matrix()) << i;
  }
  EXPECT_EQ(streamed.rejected(0), whole.rejected(0));
  EXPECT_EQ(streamed.ignored(), whole.ignored());
}

// An hour at 250 Hz through a 10 s window: no edge ever holds more than the window.
TEST(TfTrackerStream, MemoryStaysWithinTheWindowOverAnHour) {
  TfTrackerStream stream(options({"tracker"}, 10000 * kMs));
  stream.add_static({0, "world", "odom", Pose::Identity()});
  long poses = 0;
  std::int64_t widest = 0;
  for (std::int64_t i = 0; i < 3600 * 250; ++i) {
    const std::int64_t t = kT0 + i * 4 * kMs;
    Pose T = Pose::Identity();
    T.translation().x() = 1e-3 * static_cast<double>(i % 1000);
    stream.add_dynamic({t, "odom", "tracker", T});
    if (i % 50 == 0) {
      stream.add_dynamic({t, "world", "wheel", T});  // an edge on no tracker's path
      poses += static_cast<long>(stream.take_ready().size());
      const TfTree& tree = stream.tree();
      for (const char* edge : {"tracker", "wheel"}) {
        widest = std::max(widest, *tree.newest_stamp(edge) - *tree.oldest_stamp(edge));
      }
    }
  }
  stream.finish();
  poses += static_cast<long>(stream.take_ready().size());
  EXPECT_EQ(poses, 3600 * 250);
  EXPECT_LE(widest, 10000 * kMs + 200 * kMs);  // the window, and the sample at its edge
}

TEST(TfTrackerStream, AMissingPathNamesTheFramesSeenAndTheirParents) {
  TfTrackerStream stream(options({"base_link", "controller_2"}, 0));
  stream.add_static({0, "base_footprint", "base_link", Pose::Identity()});
  stream.add_dynamic({kT0, "odom", "base_footprint", Pose::Identity()});
  stream.add_dynamic({kT0, "world", "controller_2", Pose::Identity()});
  try {
    stream.finish();
    FAIL() << "finished without a path";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "no tf path from 'world' to 'base_link' (frames seen: odom (root); world (root); odom -> "
              "base_footprint (/tf, 1 sample); base_footprint -> base_link (/tf_static); world -> controller_2 (/tf, "
              "1 sample))");
  }
  // A path of static edges only has no stamps to compose at.
  TfTrackerStream still(options({"tracker"}, 0));
  still.add_static({0, "world", "tracker", Pose::Identity()});
  EXPECT_THROW(
      {
        try {
          still.finish();
        } catch (const InputError& e) {
          EXPECT_THAT(e.what(), HasSubstr("the path world -> tracker has no /tf edge"));
          throw;
        }
      },
      InputError);
  EXPECT_THROW(TfTrackerStream(options({"a", "/a"}, 0)), InputError);
  EXPECT_THROW(TfTrackerStream(options({"world"}, 0)), InputError);
}

TEST(TfTrackerStream, ASampleOlderThanOneGivenOutIsCounted) {
  TfTrackerStream stream(options({"tracker"}, 0));
  stream.add_dynamic({kT0 + 10, "world", "tracker", Pose::Identity()});
  stream.add_dynamic({kT0 + 20, "world", "tracker", Pose::Identity()});
  stream.add_dynamic({kT0 + 15, "world", "tracker", Pose::Identity()});
  stream.add_dynamic({kT0 + 20, "world", "tracker", Pose::Identity()});
  stream.finish();
  EXPECT_EQ(stream.take_ready().size(), 2u);
  EXPECT_EQ(stream.rejected(0), (std::map<std::string, long>{{"stamp not after the previous", 1}}));
  EXPECT_EQ(stream.ignored(), (std::map<std::string, long>{{"repeated stamp on world -> tracker", 1}}));
}

}  // namespace
}  // namespace camstick::drivers
