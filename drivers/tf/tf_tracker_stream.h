#pragma once
/// Tracker poses composed out of a stream of tf transforms (drivers/tf/tf_tree.h): the
/// pose of each tracker frame in a target frame (the world), T_target_tracker, at the
/// stamps of its own samples. One module for the ROS 1 and ROS 2 bag imports and nodes:
/// they convert /tf and /tf_static messages to StampedTransform and feed them here.
///
/// Which stamps: a tracker's samples are those of the lowest dynamic (/tf) edge on its
/// path to the target, its "driving" edge: the tracker's own edge when it is on /tf
/// (world -> controller_1), or the dynamic edge a static one hangs from (odom ->
/// base_footprint on /tf, base_footprint -> base_link on /tf_static, tracker base_link).
/// At each such stamp every edge of the path is composed; the other dynamic edges are
/// interpolated there. A stamp outside another dynamic edge's samples gives no pose: it
/// is counted by reason (rejected()), never extrapolated.
///
/// When: a sample is composed as soon as every other dynamic edge on its path has a
/// sample at or after its stamp (so the interpolation is decided), and at the latest
/// when it leaves the window or at finish(). Each tracker's poses come out in stamp
/// order. A sample older than one its tracker has already given out is counted
/// ("stamp not after the previous"), as are samples that left the window before the
/// tracker's path to the target was complete (a /tf_static that came late).
///
/// Memory: bounded by the window (Options::window_ns, default 10 s): the tree keeps each
/// dynamic edge's samples within the window behind that edge's newest stamp, and a
/// driving sample waits at most until its edge has moved a window past it. window_ns = 0
/// keeps a whole recording and decides what is still waiting at finish(). The results
/// are the same either way when every edge's messages arrive in their stamp order and
/// each edge reaches a stamp within the window of the driving edge passing it.
///
/// Usage (a bag import):
///   TfTrackerStream stream({"world", {"controller_1", "controller_2"}});
///   for (each /tf_static transform t) stream.add_static(t);   // in the recording's order
///   for (each /tf transform t) stream.add_dynamic(t);
///   for (const TrackerPose& p : stream.take_ready()) ...       // any time, e.g. per message
///   stream.finish();  // InputError when a tracker has no path (the tree's frames listed)
///   for (const TrackerPose& p : stream.take_ready()) ...
#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "drivers/tf/tf_tree.h"

namespace camstick::drivers {

/// One composed pose: tracker index (into Options::tracker_frames), its stamp (ns) and
/// T_target_tracker (m).
struct TrackerPose {
  std::size_t tracker = 0;
  std::int64_t stamp_ns = 0;
  Pose T_target_tracker = Pose::Identity();
};

class TfTrackerStream {
 public:
  struct Options {
    std::string target_frame = "world";
    std::vector<std::string> tracker_frames;
    /// See the header comment (ns); 0 = keep everything until finish().
    std::int64_t window_ns = 10'000'000'000;
    std::size_t max_frames = 10000;  ///< TfTree::Options::max_frames
  };

  /// InputError: no tracker, an empty frame name, a tracker named twice or named as the
  /// target, a negative window.
  explicit TfTrackerStream(Options options);

  /// A /tf_static transform (TfTree::add_static; its InputErrors).
  void add_static(const StampedTransform& transform);
  /// A /tf transform (TfTree::add_dynamic; its InputErrors). Ignored samples (repeated
  /// stamp, older than the window) are counted in ignored().
  TfAdded add_dynamic(const StampedTransform& transform);
  /// Moves out the poses composed so far.
  std::vector<TrackerPose> take_ready();
  /// End of input: decides every waiting sample. InputError naming each tracker without
  /// a path to the target, or whose path has no /tf edge, with the tree (TfTree::dump).
  void finish();

  /// Samples of tracker k's driving edge that gave no pose, by reason, e.g. "after the
  /// last stamp of odom -> base_footprint" or "stamp not after the previous".
  const std::map<std::string, long>& rejected(std::size_t tracker) const;
  /// /tf transforms the tree ignored, by reason and edge.
  const std::map<std::string, long>& ignored() const { return ignored_; }
  /// "parent -> child" of tracker k's driving edge (empty until its path is complete).
  std::string driving_edge(std::size_t tracker) const;
  /// The frames of tracker k's path, "target -> ... -> tracker" (through their common
  /// ancestor when the target is not above the tracker); empty until complete.
  std::string path_text(std::size_t tracker) const;
  const TfTree& tree() const { return tree_; }

 private:
  struct Tracker {
    std::string frame;
    std::optional<TfPath> path;
    std::string driving;  ///< child frame of the driving edge, once the path is complete
    std::int64_t cursor_ns = 0;  ///< driving stamps up to here are decided
    bool started = false;        ///< cursor_ns is set
    std::map<std::string, long> rejected;
  };
  /// Sets the path and driving edge of a tracker whose path has just become complete.
  void resolve_path(Tracker& tracker);
  /// Decides the driving samples of `tracker` up to `up_to_ns`; without `force`, stops at
  /// the first one another dynamic edge cannot decide yet.
  void decide(std::size_t k, std::int64_t up_to_ns, bool force);
  /// After a transform of the edge of `child` came in: composes what can be, decides what
  /// the edge's window is about to drop, and drops it.
  void advance(const std::string& child);

  Options options_;
  TfTree tree_;
  std::vector<Tracker> trackers_;
  std::vector<TrackerPose> ready_;
  std::map<std::string, long> ignored_;
};

}  // namespace camstick::drivers
