#pragma once
/// Puts what the live node receives on several ROS connections back into the order in
/// which `camstick fuse` reads the same samples, so that the node gives fuse's answers.
/// Each connection (a stream: the /tf topic with both controllers, one pose topic per
/// controller, one IMU topic per device) delivers in its own order, but messages of two
/// connections interleave as the network and the scheduler happen to deliver them.
/// Offline, the pose samples are read in their order and every IMU sample goes in before
/// the first pose sample stamped at or after it (offline_fusion.h); two pose streams are
/// read in (stamp, device) order. The merge holds each stream's items in arrival order
/// and releases the head that comes first in that order as soon as no other stream can
/// still deliver something that goes before it: every other live stream has delivered
/// up to its stamp (stamps rise within an IMU stream and, outside faults, within a pose
/// stream). A stream that has been silent for max_wait_s (an occluded controller, an IMU
/// that stopped) holds nothing back, and the head of the order waits at most max_wait_s
/// (the items behind it wait for it): such a release is counted (timed_out()). Whatever
/// the cause, an item released after one that fuse reads after it is counted too
/// (misordered(): e.g. the first sample of a connection that was silent, stamped before
/// what the others delivered meanwhile); from then on the answers may differ from fuse's.
/// A pose with a stamp older than its stream's previous one (a reordered message) goes
/// out right behind it, as fuse reads it in arrival order. With one stream the merge
/// passes everything through at once. Times: stamps in s (the node's origin), arrival
/// times in s of a steady clock.
#include <cstddef>
#include <deque>
#include <optional>
#include <variant>
#include <vector>

#include "core/stream/imu_sample.h"
#include "core/stream/pose_sample.h"

namespace camstick::drivers {

class StampOrderMerge {
 public:
  using Item = std::variant<PoseSample, ImuSample>;
  /// An item with the time it arrived (s, the caller's steady clock), so that a caller
  /// can tell how long it spent in the node.
  struct Released {
    Item item;
    double arrival_s;
  };

  /// `pose_streams` (1 for /tf, 2 for one topic per controller) and `imu_streams`
  /// (0 to 3); streams are numbered poses first, then IMUs. max_wait_s > 0 (s).
  StampOrderMerge(int pose_streams, int imu_streams, double max_wait_s);

  /// Queues an item that arrived on `stream` at time `arrival_s` (s, steady clock).
  void push(int stream, const Item& item, double arrival_s);
  /// The items whose turn has come by time `now_s` (s, the same clock), in release order.
  std::vector<Released> release(double now_s);
  /// Everything still held, in release order (at shutdown).
  std::vector<Released> release_all();

  int streams() const { return static_cast<int>(queues_.size()); }
  long timed_out() const { return timed_out_; }    ///< items released because they waited max_wait_s
  long misordered() const { return misordered_; }  ///< items released after one fuse reads after them
  std::size_t held() const;                        ///< items waiting now

 private:
  /// Where an item goes in fuse's order: stamp (NaN first), IMU before pose, device.
  struct Key {
    double t_s;
    int kind;  // 0 IMU, 1 pose
    int device;
    bool operator<(const Key& o) const;
  };
  static Key key_of(const Item& item);
  /// The stream whose head goes out next (-1 when every queue is empty).
  int next_stream() const;
  /// True when no other stream can still deliver something that goes before `key`.
  bool others_have_passed(int stream, const Key& key, double now_s) const;

  double max_wait_s_;
  std::vector<std::deque<Released>> queues_;
  std::vector<double> newest_t_s_;      ///< per stream: the last finite stamp delivered (-inf before)
  std::vector<double> last_arrival_s_;  ///< per stream (the first push's time before its first item)
  /// Bookkeeping of misordered(): the greatest key released, and per stream its own.
  void count_release(int stream, const Key& key);
  std::optional<Key> greatest_released_;
  std::vector<std::optional<Key>> greatest_released_in_stream_;
  bool started_ = false;
  long timed_out_ = 0, misordered_ = 0;
};

}  // namespace camstick::drivers
