#pragma once
/// The tf tree of a recording or a live system, without ROS: frames joined by parent
/// edges, each edge the pose T_parent_child of its child frame in its parent.
///   - A /tf_static edge is valid for all time; a later static for the same child
///     replaces it, as tf2's static cache does.
///   - A /tf edge is dynamic: a time series of samples. Between two samples the pose is
///     interpolated (translation linearly, rotation by slerp; core/geometry/pose_ops.h);
///     before the first or after the last there is no pose (never extrapolated).
/// Every frame has at most one parent and the edges form no cycle (tf2's tree): a second
/// parent, a cycle, or a child on both /tf and /tf_static is an InputError.
///
/// Memory: with Options::window_ns > 0 a dynamic edge keeps only its samples within the
/// window behind its own newest stamp (as tf2's time cache does), plus the one sample at
/// or just before the window's start so that every stamp inside it can still be
/// interpolated; with 0 it keeps everything (a whole recording in memory). One edge's
/// stamps never drop another edge's samples (a damaged stamp far in the future costs
/// only its own edge). The number of frames is capped by Options::max_frames.
/// Plain C++ on core types: the ROS 1 and ROS 2 imports and nodes feed it from their own
/// message types (drivers/tf/tf_tracker_stream.h composes controller poses from it).
///
/// Example, a tracker below a chain (odom -> base_footprint on /tf at 50 Hz,
/// base_footprint -> base_link on /tf_static, world -> odom on /tf_static):
///   TfTree tree;
///   tree.add_static({0, "world", "odom", T_world_odom});
///   tree.add_static({0, "base_footprint", "base_link", T_footprint_link});
///   tree.add_dynamic({stamp_ns, "odom", "base_footprint", T_odom_footprint});  // per message
///   TfLookup l = tree.lookup("world", "base_link", stamp_ns);  // l.T = T_world_base_link
#include <cstddef>
#include <cstdint>
#include <deque>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "core/geometry/types.h"

namespace camstick::drivers {

/// One transform as tf carries it (geometry_msgs/TransformStamped without ROS): the pose
/// of frame `child` in frame `parent`, T_parent_child (m, rotation matrix), stamped
/// `stamp_ns` (ns on the recording's clock; ignored for static transforms).
struct StampedTransform {
  std::int64_t stamp_ns = 0;
  std::string parent;
  std::string child;
  Pose T_parent_child = Pose::Identity();
};

/// A frame name without tf1's leading '/' ("/world" and "world" are one frame).
std::string normalized_frame(const std::string& frame);

/// Why a lookup gave no pose.
enum class TfStatus {
  kOk,
  kNoPath,            ///< the two frames are not joined by the tree (yet)
  kBeforeFirstStamp,  ///< a dynamic edge on the path has no sample at or before the stamp
  kAfterLastStamp,    ///< a dynamic edge on the path has no sample at or after the stamp
  kEvicted,           ///< the stamp is older than what the window kept of an edge
};

/// "ok", "no path", "before the first stamp", "after the last stamp", "older than the window".
std::string to_string(TfStatus status);

struct TfLookup {
  TfStatus status = TfStatus::kNoPath;
  Pose T = Pose::Identity();  ///< T_target_source when status == kOk (m)
  std::string edge;           ///< the edge without a pose, "parent -> child" (else empty)
  bool ok() const { return status == TfStatus::kOk; }
};

/// What add_dynamic did with a sample.
enum class TfAdded {
  kInserted,
  kRepeatedStamp,     ///< the edge has a sample at this stamp already: ignored, as tf2 does
  kOlderThanWindow,   ///< older than the window behind the edge's newest stamp: ignored
};

/// One edge of the path between two frames: the child frame whose edge it is, and
/// whether the pose is applied forward (an edge from the common ancestor down to the
/// source) or inverted (down to the target).
struct TfPathStep {
  std::string child;
  bool dynamic = false;
};

/// The path between `target` and `source` through their lowest common ancestor: the
/// edges from the source up to it, and from the target up to it (each list lowest first).
struct TfPath {
  std::vector<TfPathStep> source_up;
  std::vector<TfPathStep> target_up;
};

class TfTree {
 public:
  struct Options {
    /// Dynamic samples kept behind each edge's newest stamp (ns); 0 keeps every sample.
    std::int64_t window_ns = 0;
    /// Most distinct frames (a damaged recording could name millions): InputError beyond.
    std::size_t max_frames = 10000;
  };

  TfTree() = default;
  explicit TfTree(Options options);

  /// Adds a /tf_static transform (replacing an earlier static of the same child).
  /// InputError: parent == child, a second parent of the child, a child that is dynamic
  /// already, a cycle, or more than max_frames frames. Frame names are normalized_frame'd.
  void add_static(const StampedTransform& transform);
  /// Adds a /tf sample, in stamp order within its edge (an older one is inserted where it
  /// belongs). The same InputErrors as add_static (a child that is static already).
  TfAdded add_dynamic(const StampedTransform& transform);

  /// T_target_source at stamp_ns: the edges composed along the tree, dynamic ones
  /// interpolated at stamp_ns. No pose (and why) when the frames are not joined or a
  /// dynamic edge has no sample on either side of the stamp.
  TfLookup lookup(const std::string& target, const std::string& source, std::int64_t stamp_ns) const;
  /// The path between two frames, or nullopt when they are not joined.
  std::optional<TfPath> path(const std::string& target, const std::string& source) const;
  /// The pose of one edge (named by its child frame) at stamp_ns.
  TfLookup edge_pose(const std::string& child, std::int64_t stamp_ns) const;

  /// Drops the samples of the dynamic edge of `child` that its window no longer needs:
  /// those before window_start_ns(child), except the newest one at or before it (the
  /// lower neighbour of stamps just after it). Returns how many were dropped.
  /// add_dynamic does not call it: tf_tracker_stream.h decides the samples it still
  /// needs first.
  long evict(const std::string& child);
  /// The edge's newest stamp - window_ns: samples before it are dropped by evict(); the
  /// lowest int64 without a window or samples.
  std::int64_t window_start_ns(const std::string& child) const;

  bool has_frame(const std::string& frame) const;
  /// The parent of `frame`, or nullopt for a root or an unknown frame.
  std::optional<std::string> parent_of(const std::string& frame) const;
  bool is_dynamic(const std::string& child) const;
  /// Newest and oldest kept stamp of a dynamic edge (nullopt when it holds none).
  std::optional<std::int64_t> newest_stamp(const std::string& child) const;
  std::optional<std::int64_t> oldest_stamp(const std::string& child) const;
  /// The kept samples of a dynamic edge with stamps in (after_ns, up_to_ns], in order.
  std::vector<std::int64_t> stamps_between(const std::string& child, std::int64_t after_ns,
                                           std::int64_t up_to_ns) const;
  /// Samples dropped from a dynamic edge by the window so far.
  long evicted(const std::string& child) const;
  /// "parent -> child" of the edge of `child`.
  std::string edge_name(const std::string& child) const;

  /// The tree for error messages, one line: the roots ("world (root)"), then every frame
  /// with its parent, "parent -> child (/tf_static)" or "parent -> child (/tf, N
  /// samples)", at most `max_lines` entries (then "... and N more").
  std::string dump(std::size_t max_lines = 64) const;

 private:
  struct Edge {
    std::string parent;
    bool dynamic = false;
    Pose static_pose = Pose::Identity();
    std::deque<std::pair<std::int64_t, Pose>> samples;  ///< dynamic: sorted by stamp
    long received = 0;
    long evicted = 0;
  };
  /// Checks and creates the edge of t.child (InputError as documented above).
  Edge& edge_for(const StampedTransform& t, bool dynamic);
  void add_frame(const std::string& frame);
  /// The frames from `frame` up to its root, `frame` first.
  std::vector<std::string> ancestors(const std::string& frame) const;

  Options options_;
  std::map<std::string, Edge> edges_;  ///< by child frame
  std::set<std::string> frames_;       ///< every frame named
};

}  // namespace camstick::drivers
