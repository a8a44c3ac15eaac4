#include "drivers/live/stamp_order_merge.h"

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace camstick::drivers {
namespace {

constexpr double kNever = -std::numeric_limits<double>::infinity();

}  // namespace

StampOrderMerge::StampOrderMerge(int pose_streams, int imu_streams, double max_wait_s) : max_wait_s_(max_wait_s) {
  if (pose_streams < 1 || pose_streams > 2 || imu_streams < 0 || imu_streams > 3 || !(max_wait_s > 0.0)) {
    throw std::invalid_argument(
        fmt::format("StampOrderMerge: {} pose and {} IMU streams, max wait {} s (expected 1-2, 0-3, > 0)", pose_streams,
                    imu_streams, max_wait_s));
  }
  const size_t n = static_cast<size_t>(pose_streams + imu_streams);
  queues_.resize(n);
  newest_t_s_.assign(n, kNever);
  greatest_released_in_stream_.resize(n);
  last_arrival_s_.assign(n, kNever);
}

bool StampOrderMerge::Key::operator<(const Key& o) const {
  if (t_s != o.t_s) return t_s < o.t_s;
  if (kind != o.kind) return kind < o.kind;
  return device < o.device;
}

StampOrderMerge::Key StampOrderMerge::key_of(const Item& item) {
  if (const auto* pose = std::get_if<PoseSample>(&item)) {
    return {std::isnan(pose->t_s) ? kNever : pose->t_s, 1, pose->device};
  }
  const ImuSample& imu = std::get<ImuSample>(item);
  return {std::isnan(imu.t_s) ? kNever : imu.t_s, 0, imu.device};
}

void StampOrderMerge::push(int stream, const Item& item, double arrival_s) {
  if (stream < 0 || stream >= streams())
    throw std::invalid_argument(fmt::format("StampOrderMerge: no stream {}", stream));
  if (!started_) {
    // A stream that has not delivered yet counts as live for max_wait_s from the start.
    started_ = true;
    last_arrival_s_.assign(queues_.size(), arrival_s);
  }
  const size_t s = static_cast<size_t>(stream);
  queues_[s].push_back({item, arrival_s});
  // The stream's last stamp, not its greatest: one bogus future stamp must not make the
  // stream hold nothing back from then on (after a reordered message this is conservative).
  const double t = key_of(item).t_s;
  if (std::isfinite(t)) newest_t_s_[s] = t;
  last_arrival_s_[s] = arrival_s;
}

int StampOrderMerge::next_stream() const {
  int best = -1;
  Key best_key{};
  for (size_t s = 0; s < queues_.size(); ++s) {
    if (queues_[s].empty()) continue;
    const Key k = key_of(queues_[s].front().item);
    if (best < 0 || k < best_key) {
      best = static_cast<int>(s);
      best_key = k;
    }
  }
  return best;
}

bool StampOrderMerge::others_have_passed(int stream, const Key& key, double now_s) const {
  for (size_t o = 0; o < queues_.size(); ++o) {
    if (static_cast<int>(o) == stream || !queues_[o].empty()) continue;  // a held head goes after this one
    if (now_s - last_arrival_s_[o] >= max_wait_s_) continue;             // silent: holds nothing back
    // Its next item has a stamp after its newest (IMU streams rise strictly; at an equal
    // stamp a pose goes after an IMU sample), so it goes after `key` once newest >= key.
    if (!(newest_t_s_[o] >= key.t_s)) return false;
  }
  return true;
}

void StampOrderMerge::count_release(int stream, const Key& key) {
  std::optional<Key>& own = greatest_released_in_stream_[static_cast<size_t>(stream)];
  // Behind something already released, other than its own stream's predecessor (a
  // reordered message, which fuse reads in arrival order too).
  const bool reordered_in_stream = own && key < *own;
  if (greatest_released_ && key < *greatest_released_ && !reordered_in_stream) ++misordered_;
  if (!own || *own < key) own = key;
  if (!greatest_released_ || *greatest_released_ < key) greatest_released_ = key;
}

std::vector<StampOrderMerge::Released> StampOrderMerge::release(double now_s) {
  std::vector<Released> out;
  for (int s = next_stream(); s >= 0; s = next_stream()) {
    std::deque<Released>& queue = queues_[static_cast<size_t>(s)];
    const Released& head = queue.front();
    if (!others_have_passed(s, key_of(head.item), now_s)) {
      if (now_s - head.arrival_s < max_wait_s_) break;
      ++timed_out_;
    }
    count_release(s, key_of(head.item));
    out.push_back(head);
    queue.pop_front();
  }
  return out;
}

std::vector<StampOrderMerge::Released> StampOrderMerge::release_all() {
  std::vector<Released> out;
  for (int s = next_stream(); s >= 0; s = next_stream()) {
    std::deque<Released>& queue = queues_[static_cast<size_t>(s)];
    count_release(s, key_of(queue.front().item));
    out.push_back(queue.front());
    queue.pop_front();
  }
  return out;
}

std::size_t StampOrderMerge::held() const {
  std::size_t n = 0;
  for (const auto& q : queues_) n += q.size();
  return n;
}

}  // namespace camstick::drivers
