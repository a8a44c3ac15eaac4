#pragma once
/// Puts one stream of stamped samples back into stamp order while it streams, holding only
/// a window: a recording delivers messages in receive order, and header stamps may come a
/// little out of order (a driver's threads, a recorder's queues). A sample is held until
/// the stream's newest stamp is `window_ns` past it, then released in stamp order (equal
/// stamps in arrival order); release(all) at the end gives out the rest.
///
/// A single stamp more than a window ahead of the newest (a damaged stamp) does not move
/// the newest: it waits at the end of the order, so that the samples after it are not
/// released early; a second one within a window of it confirms a real jump in time (a
/// paused recording), and the newest moves. Memory: the samples of one window, plus one
/// per unconfirmed far stamp.
#include <cstdint>
#include <deque>
#include <limits>
#include <optional>
#include <utility>

namespace camstick::ros2 {

template <typename T>
class StampOrderBuffer {
 public:
  explicit StampOrderBuffer(std::int64_t window_ns) : window_ns_(window_ns) {}

  void push(std::int64_t stamp_ns, T value) {
    advance(stamp_ns);
    auto at = items_.end();
    while (at != items_.begin() && std::prev(at)->first > stamp_ns) --at;
    items_.insert(at, {stamp_ns, std::move(value)});
  }

  /// Calls sink(stamp_ns, T&&) for every sample the window has passed (every one when
  /// `all`), in stamp order.
  template <typename Sink>
  void release(Sink&& sink, bool all = false) {
    while (!items_.empty() && (all || items_.front().first < newest_ - window_ns_)) {
      std::pair<std::int64_t, T> item = std::move(items_.front());
      items_.pop_front();
      sink(item.first, std::move(item.second));
    }
  }

  std::size_t held() const { return items_.size(); }

 private:
  void advance(std::int64_t stamp_ns) {
    if (newest_ == kNone || stamp_ns <= newest_ + window_ns_) {
      if (newest_ == kNone || stamp_ns > newest_) newest_ = stamp_ns;
      return;
    }
    if (far_ && stamp_ns - *far_ <= window_ns_ && *far_ - stamp_ns <= window_ns_) {
      newest_ = std::max(stamp_ns, *far_);
      far_.reset();
    } else {
      far_ = stamp_ns;
    }
  }

  static constexpr std::int64_t kNone = std::numeric_limits<std::int64_t>::min();
  std::int64_t window_ns_;
  std::int64_t newest_ = kNone;
  std::optional<std::int64_t> far_;
  std::deque<std::pair<std::int64_t, T>> items_;
};

}  // namespace camstick::ros2
