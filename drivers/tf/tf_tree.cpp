#include "drivers/tf/tf_tree.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/errors.h"
#include "core/geometry/pose_ops.h"

namespace camstick::drivers {
namespace {

constexpr double kRotationTolerance = 1e-6;

bool finite_rigid(const Pose& T) {
  if (!T.matrix().allFinite()) return false;
  const Eigen::Matrix3d R = T.linear();
  return (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() < kRotationTolerance &&
         R.determinant() > 0.0;
}

}  // namespace

std::string normalized_frame(const std::string& frame) {
  return !frame.empty() && frame[0] == '/' ? frame.substr(1) : frame;
}

std::string to_string(TfStatus status) {
  switch (status) {
    case TfStatus::kOk: return "ok";
    case TfStatus::kNoPath: return "no path";
    case TfStatus::kBeforeFirstStamp: return "before the first stamp";
    case TfStatus::kAfterLastStamp: return "after the last stamp";
    case TfStatus::kEvicted: return "older than the window";
  }
  return "unknown";
}

TfTree::TfTree(Options options) : options_(options) {
  if (options_.window_ns < 0) {
    throw InputError(fmt::format("TfTree::Options::window_ns = {} (expected >= 0; 0 keeps every sample)",
                                 options_.window_ns));
  }
}

void TfTree::add_frame(const std::string& frame) {
  if (frames_.count(frame)) return;
  if (frames_.size() >= options_.max_frames) {
    throw InputError(fmt::format("more than {} tf frames (at '{}'; expected a tree of at most {} frames)",
                                 options_.max_frames, frame, options_.max_frames));
  }
  frames_.insert(frame);
}

std::vector<std::string> TfTree::ancestors(const std::string& frame) const {
  std::vector<std::string> out{frame};
  // The tree has no cycle (edge_for refuses them); the bound only guards that invariant.
  for (std::size_t i = 0; i <= edges_.size(); ++i) {
    const auto it = edges_.find(out.back());
    if (it == edges_.end()) return out;
    out.push_back(it->second.parent);
  }
  throw std::logic_error("TfTree: a cycle in the tree at " + frame);
}

TfTree::Edge& TfTree::edge_for(const StampedTransform& t, bool dynamic) {
  const std::string parent = normalized_frame(t.parent), child = normalized_frame(t.child);
  const char* topic = dynamic ? "/tf" : "/tf_static";
  if (parent.empty() || child.empty()) {
    throw InputError(fmt::format("{} transform '{}' -> '{}' has an empty frame name (expected a parent and a child "
                                 "frame)",
                                 topic, parent, child));
  }
  if (parent == child) {
    throw InputError(fmt::format("{} transform {} -> {}: a frame cannot be its own parent", topic, parent, child));
  }
  if (!finite_rigid(t.T_parent_child)) {
    throw InputError(fmt::format("{} transform {} -> {} is not a finite rigid transform (expected a finite "
                                 "translation and a rotation)",
                                 topic, parent, child));
  }
  const auto it = edges_.find(child);
  if (it != edges_.end()) {
    Edge& e = it->second;
    if (e.dynamic != dynamic) {
      throw InputError(fmt::format("frame '{}' is on {} (parent '{}') and on {} (parent '{}'; expected each frame's "
                                   "edge on one of /tf and /tf_static)",
                                   child, e.dynamic ? "/tf" : "/tf_static", e.parent, topic, parent));
    }
    if (e.parent != parent) {
      throw InputError(fmt::format("frame '{}' has two parents, '{}' and '{}' (on {}; expected one parent per frame, "
                                   "as in tf's tree)",
                                   child, e.parent, parent, topic));
    }
    return e;
  }
  const std::vector<std::string> up = ancestors(parent);
  if (std::find(up.begin(), up.end(), child) != up.end()) {
    std::string chain;
    for (const std::string& f : up) chain += (chain.empty() ? "" : " <- ") + f;
    throw InputError(fmt::format("{} transform {} -> {} closes a cycle ({}; expected a tree)", topic, parent, child,
                                 chain));
  }
  add_frame(parent);
  add_frame(child);
  Edge& e = edges_[child];
  e.parent = parent;
  e.dynamic = dynamic;
  return e;
}

void TfTree::add_static(const StampedTransform& transform) {
  Edge& e = edge_for(transform, false);
  e.static_pose = transform.T_parent_child;
  ++e.received;
}

TfAdded TfTree::add_dynamic(const StampedTransform& transform) {
  Edge& e = edge_for(transform, true);
  auto& s = e.samples;
  if (s.empty() || transform.stamp_ns > s.back().first) {
    s.emplace_back(transform.stamp_ns, transform.T_parent_child);
  } else {
    if (transform.stamp_ns < window_start_ns(normalized_frame(transform.child))) return TfAdded::kOlderThanWindow;
    const auto at = std::lower_bound(s.begin(), s.end(), transform.stamp_ns,
                                     [](const auto& sample, std::int64_t t) { return sample.first < t; });
    if (at != s.end() && at->first == transform.stamp_ns) return TfAdded::kRepeatedStamp;
    s.emplace(at, transform.stamp_ns, transform.T_parent_child);
  }
  ++e.received;
  return TfAdded::kInserted;
}

std::int64_t TfTree::window_start_ns(const std::string& child) const {
  constexpr std::int64_t kLowest = std::numeric_limits<std::int64_t>::min();
  const auto it = edges_.find(child);
  if (options_.window_ns == 0 || it == edges_.end() || it->second.samples.empty()) return kLowest;
  const std::int64_t newest = it->second.samples.back().first;
  return newest < kLowest + options_.window_ns ? kLowest : newest - options_.window_ns;
}

long TfTree::evict(const std::string& child) {
  const auto it = edges_.find(child);
  if (it == edges_.end() || !it->second.dynamic) return 0;
  const std::int64_t start = window_start_ns(child);
  Edge& e = it->second;
  long n = 0;
  while (e.samples.size() >= 2 && e.samples[1].first <= start) {
    e.samples.pop_front();
    ++n;
  }
  e.evicted += n;
  return n;
}

TfLookup TfTree::edge_pose(const std::string& child, std::int64_t stamp_ns) const {
  TfLookup out;
  const auto it = edges_.find(child);
  if (it == edges_.end()) return out;
  const Edge& e = it->second;
  if (!e.dynamic) {
    out.status = TfStatus::kOk;
    out.T = e.static_pose;
    return out;
  }
  out.edge = e.parent + " -> " + child;
  const auto& s = e.samples;
  const auto after = std::lower_bound(s.begin(), s.end(), stamp_ns,
                                      [](const auto& sample, std::int64_t t) { return sample.first < t; });
  if (after != s.end() && after->first == stamp_ns) {
    out.status = TfStatus::kOk;
    out.T = after->second;
    out.edge.clear();
    return out;
  }
  if (after == s.begin()) {
    out.status = e.evicted > 0 ? TfStatus::kEvicted : TfStatus::kBeforeFirstStamp;
    return out;
  }
  if (after == s.end()) {
    out.status = TfStatus::kAfterLastStamp;
    return out;
  }
  const auto before = after - 1;
  // Differences of int64 ns first: the weight keeps full precision near 1.7e18 ns.
  const double alpha =
      static_cast<double>(stamp_ns - before->first) / static_cast<double>(after->first - before->first);
  out.status = TfStatus::kOk;
  out.T = interpolate_decoupled(before->second, after->second, alpha);
  out.edge.clear();
  return out;
}

std::optional<TfPath> TfTree::path(const std::string& target_frame, const std::string& source_frame) const {
  const std::string target = normalized_frame(target_frame), source = normalized_frame(source_frame);
  if (!frames_.count(target) || !frames_.count(source)) return std::nullopt;
  const std::vector<std::string> from_source = ancestors(source), from_target = ancestors(target);
  const auto common = std::find_first_of(from_source.begin(), from_source.end(), from_target.begin(),
                                         from_target.end());
  if (common == from_source.end()) return std::nullopt;
  TfPath p;
  for (auto f = from_source.begin(); f != common; ++f) p.source_up.push_back({*f, edges_.at(*f).dynamic});
  for (const std::string& f : from_target) {
    if (f == *common) break;
    p.target_up.push_back({f, edges_.at(f).dynamic});
  }
  return p;
}

TfLookup TfTree::lookup(const std::string& target, const std::string& source, std::int64_t stamp_ns) const {
  TfLookup out;
  const std::optional<TfPath> p = path(target, source);
  if (!p) return out;
  // T_ancestor_frame over one side of the path: the edges multiplied from the ancestor
  // down; a single edge is returned as it is (a direct world -> tracker edge stays exact).
  const auto down_to = [&](const std::vector<TfPathStep>& up, Pose& T) -> bool {
    for (auto step = up.rbegin(); step != up.rend(); ++step) {
      const TfLookup e = edge_pose(step->child, stamp_ns);
      if (!e.ok()) {
        out = e;
        return false;
      }
      T = step == up.rbegin() ? e.T : T * e.T;
    }
    return true;
  };
  Pose T_ancestor_source = Pose::Identity(), T_ancestor_target = Pose::Identity();
  if (!down_to(p->source_up, T_ancestor_source) || !down_to(p->target_up, T_ancestor_target)) return out;
  out.status = TfStatus::kOk;
  out.edge.clear();
  out.T = p->target_up.empty() ? T_ancestor_source : T_ancestor_target.inverse() * T_ancestor_source;
  return out;
}

bool TfTree::has_frame(const std::string& frame) const { return frames_.count(normalized_frame(frame)) > 0; }

std::optional<std::string> TfTree::parent_of(const std::string& frame) const {
  const auto it = edges_.find(normalized_frame(frame));
  if (it == edges_.end()) return std::nullopt;
  return it->second.parent;
}

bool TfTree::is_dynamic(const std::string& child) const {
  const auto it = edges_.find(child);
  return it != edges_.end() && it->second.dynamic;
}

std::optional<std::int64_t> TfTree::newest_stamp(const std::string& child) const {
  const auto it = edges_.find(child);
  if (it == edges_.end() || it->second.samples.empty()) return std::nullopt;
  return it->second.samples.back().first;
}

std::optional<std::int64_t> TfTree::oldest_stamp(const std::string& child) const {
  const auto it = edges_.find(child);
  if (it == edges_.end() || it->second.samples.empty()) return std::nullopt;
  return it->second.samples.front().first;
}

std::vector<std::int64_t> TfTree::stamps_between(const std::string& child, std::int64_t after_ns,
                                                 std::int64_t up_to_ns) const {
  std::vector<std::int64_t> out;
  const auto it = edges_.find(child);
  if (it == edges_.end()) return out;
  const auto& s = it->second.samples;
  auto at = std::upper_bound(s.begin(), s.end(), after_ns,
                             [](std::int64_t t, const auto& sample) { return t < sample.first; });
  for (; at != s.end() && at->first <= up_to_ns; ++at) out.push_back(at->first);
  return out;
}

long TfTree::evicted(const std::string& child) const {
  const auto it = edges_.find(child);
  return it == edges_.end() ? 0 : it->second.evicted;
}

std::string TfTree::edge_name(const std::string& child) const {
  const auto it = edges_.find(child);
  return it == edges_.end() ? child : it->second.parent + " -> " + child;
}

std::string TfTree::dump(std::size_t max_lines) const {
  std::vector<std::string> lines;
  for (const std::string& frame : frames_) {
    if (!edges_.count(frame)) lines.push_back(frame + " (root)");
  }
  for (const auto& [child, e] : edges_) {
    lines.push_back(e.dynamic ? fmt::format("{} -> {} (/tf, {} sample{})", e.parent, child, e.received,
                                            e.received == 1 ? "" : "s")
                              : fmt::format("{} -> {} (/tf_static)", e.parent, child));
  }
  if (lines.empty()) return "no frames";
  std::string out;
  for (std::size_t i = 0; i < lines.size() && i < max_lines; ++i) out += (i ? "; " : "") + lines[i];
  if (lines.size() > max_lines) out += fmt::format("; ... and {} more", lines.size() - max_lines);
  return out;
}

}  // namespace camstick::drivers
