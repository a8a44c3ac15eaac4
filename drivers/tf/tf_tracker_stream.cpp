#include "drivers/tf/tf_tracker_stream.h"

#include <fmt/format.h>

#include <limits>
#include <set>

#include "core/errors.h"

namespace camstick::drivers {
namespace {

constexpr std::int64_t kLatest = std::numeric_limits<std::int64_t>::max();

TfTree::Options tree_options(const TfTrackerStream::Options& o) {
  TfTree::Options t;
  t.window_ns = o.window_ns;
  t.max_frames = o.max_frames;
  return t;
}

}  // namespace

TfTrackerStream::TfTrackerStream(Options options) : options_(std::move(options)), tree_(tree_options(options_)) {
  options_.target_frame = normalized_frame(options_.target_frame);
  if (options_.target_frame.empty()) throw InputError("tf: empty target frame (expected e.g. world)");
  if (options_.tracker_frames.empty()) throw InputError("tf: no tracker frame (expected at least one)");
  std::set<std::string> seen;
  for (const std::string& name : options_.tracker_frames) {
    const std::string frame = normalized_frame(name);
    if (frame.empty()) throw InputError("tf: empty tracker frame name (expected a tf child frame)");
    if (frame == options_.target_frame) {
      throw InputError(fmt::format("tf: tracker frame '{}' is the target frame (expected a frame below it)", frame));
    }
    if (!seen.insert(frame).second) {
      throw InputError(fmt::format("tf: tracker frame '{}' named twice (expected one frame per tracker)", frame));
    }
    trackers_.push_back({frame, std::nullopt, "", 0, false, {}});
  }
}

void TfTrackerStream::add_static(const StampedTransform& transform) {
  tree_.add_static(transform);
  advance(normalized_frame(transform.child));
}

TfAdded TfTrackerStream::add_dynamic(const StampedTransform& transform) {
  const std::string child = normalized_frame(transform.child);
  // A driving sample older than what its tracker gave out already cannot join the
  // tracker's (increasing) series.
  std::vector<std::size_t> late;
  for (std::size_t k = 0; k < trackers_.size(); ++k) {
    const Tracker& t = trackers_[k];
    if (t.driving == child && t.started && transform.stamp_ns < t.cursor_ns) late.push_back(k);
  }
  const TfAdded added = tree_.add_dynamic(transform);
  if (added == TfAdded::kRepeatedStamp) {
    ++ignored_["repeated stamp on " + tree_.edge_name(child)];
  } else if (added == TfAdded::kOlderThanWindow) {
    ++ignored_["older than the window on " + tree_.edge_name(child)];
  } else {
    for (std::size_t k : late) ++trackers_[k].rejected["stamp not after the previous"];
  }
  advance(child);
  return added;
}

void TfTrackerStream::resolve_path(Tracker& t) {
  t.path = tree_.path(options_.target_frame, t.frame);
  if (!t.path) return;
  for (const auto* side : {&t.path->source_up, &t.path->target_up}) {
    for (const TfPathStep& step : *side) {
      if (step.dynamic && t.driving.empty()) t.driving = step.child;
    }
  }
  // Samples the window dropped while the path was incomplete never had a chance.
  if (!t.driving.empty() && tree_.evicted(t.driving) > 0) {
    t.rejected["older than the window before the path to " + options_.target_frame + " was complete"] +=
        tree_.evicted(t.driving);
  }
}

void TfTrackerStream::decide(std::size_t k, std::int64_t up_to_ns, bool force) {
  Tracker& t = trackers_[k];
  if (t.driving.empty()) return;
  const std::int64_t after = t.started ? t.cursor_ns : std::numeric_limits<std::int64_t>::min();
  for (const std::int64_t stamp : tree_.stamps_between(t.driving, after, up_to_ns)) {
    if (!force) {
      bool decidable = true;
      for (const auto* side : {&t.path->source_up, &t.path->target_up}) {
        for (const TfPathStep& step : *side) {
          if (!step.dynamic || step.child == t.driving) continue;
          const auto newest = tree_.newest_stamp(step.child);
          if (!newest || *newest < stamp) decidable = false;
        }
      }
      if (!decidable) return;
    }
    const TfLookup l = tree_.lookup(options_.target_frame, t.frame, stamp);
    if (l.ok()) {
      ready_.push_back({k, stamp, l.T});
    } else {
      ++t.rejected[fmt::format("{} of {}", to_string(l.status), l.edge)];
    }
    t.cursor_ns = stamp;
    t.started = true;
  }
}

void TfTrackerStream::advance(const std::string& child) {
  for (std::size_t k = 0; k < trackers_.size(); ++k) {
    if (!trackers_[k].path) resolve_path(trackers_[k]);
    decide(k, kLatest, false);
  }
  if (!tree_.is_dynamic(child)) return;
  const std::int64_t start = tree_.window_start_ns(child);
  if (start == std::numeric_limits<std::int64_t>::min()) return;
  // What the edge's window is about to drop is decided with what the tree has now.
  for (std::size_t k = 0; k < trackers_.size(); ++k) {
    if (trackers_[k].driving == child) decide(k, start - 1, true);
  }
  tree_.evict(child);
}

std::vector<TrackerPose> TfTrackerStream::take_ready() {
  std::vector<TrackerPose> out;
  out.swap(ready_);
  return out;
}

void TfTrackerStream::finish() {
  std::string problems;
  for (std::size_t k = 0; k < trackers_.size(); ++k) {
    Tracker& t = trackers_[k];
    if (!t.path) resolve_path(t);
    if (!t.path) {
      const std::string missing = !tree_.has_frame(options_.target_frame) ? options_.target_frame
                                  : !tree_.has_frame(t.frame)             ? t.frame
                                                                          : "";
      problems += fmt::format("{}no tf path from '{}' to '{}'{}", problems.empty() ? "" : "; ", options_.target_frame,
                              t.frame, missing.empty() ? "" : " (no frame '" + missing + "' on /tf or /tf_static)");
    } else if (t.driving.empty()) {
      problems += fmt::format("{}the path {} has no /tf edge (expected a moving tracker: its stamps come from /tf)",
                              problems.empty() ? "" : "; ", path_text(k));
    } else {
      decide(k, kLatest, true);
    }
  }
  if (!problems.empty()) throw InputError(problems + " (frames seen: " + tree_.dump() + ")");
}

const std::map<std::string, long>& TfTrackerStream::rejected(std::size_t tracker) const {
  return trackers_.at(tracker).rejected;
}

std::string TfTrackerStream::driving_edge(std::size_t tracker) const {
  const Tracker& t = trackers_.at(tracker);
  return t.driving.empty() ? "" : tree_.edge_name(t.driving);
}

std::string TfTrackerStream::path_text(std::size_t tracker) const {
  const Tracker& t = trackers_.at(tracker);
  if (!t.path) return "";
  // From the target up to the common ancestor, then down to the tracker.
  std::string out = options_.target_frame;
  for (const TfPathStep& step : t.path->target_up) out += " -> " + tree_.parent_of(step.child).value_or("?");
  for (auto step = t.path->source_up.rbegin(); step != t.path->source_up.rend(); ++step) out += " -> " + step->child;
  return out;
}

}  // namespace camstick::drivers
