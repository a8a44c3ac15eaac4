#include "core/handeye/sample.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "core/errors.h"
#include "core/stream/trajectory_lookup.h"

namespace camstick::handeye {
namespace {

bool finite(const Pose& T) { return T.matrix().allFinite(); }

}  // namespace

void SampleOptions::validate() const {
  if (!(max_tracking_gap_s > 0.0) || !std::isfinite(max_tracking_gap_s)) {
    throw InputError(fmt::format("calibration.max_tracking_gap_s = {} (expected a finite time > 0 s)",
                                 max_tracking_gap_s));
  }
}

long SampleSet::rejected_count() const {
  long total = 0;
  for (const auto& [name, count] : rejected) total += count;
  return total;
}

SampleSet build_samples(const Trajectory& controller_1, const Trajectory& controller_2,
                        const Trajectory& target_in_camera, const std::vector<ImageStamp>& images,
                        const SampleOptions& options) {
  options.validate();
  SampleSet out;
  // Images without a detection: stamps are written with 9 decimals, so 1 us matches them.
  constexpr double kStampTolerance_s = 1e-6;
  for (const ImageStamp& image : images) {
    const auto it = std::lower_bound(target_in_camera.begin(), target_in_camera.end(),
                                     image.t_s - kStampTolerance_s,
                                     [](const StampedPose& s, double t) { return s.t_s < t; });
    if (it == target_in_camera.end() || it->t_s > image.t_s + kStampTolerance_s) {
      ++out.rejected[reason::kTargetNotDetected];
    }
  }
  for (const StampedPose& observation : target_in_camera) {
    const Lookup h1 = pose_at(controller_1, observation.t_s, options.max_tracking_gap_s);
    const Lookup h2 = pose_at(controller_2, observation.t_s, options.max_tracking_gap_s);
    const char* rejection = nullptr;
    if (h1.status == LookupStatus::kMissing) {
      rejection = reason::kNoTracking1;
    } else if (h2.status == LookupStatus::kMissing) {
      rejection = reason::kNoTracking2;
    } else if (h1.status == LookupStatus::kGap) {
      rejection = reason::kTrackingGap1;
    } else if (h2.status == LookupStatus::kGap) {
      rejection = reason::kTrackingGap2;
    } else if (h1.status == LookupStatus::kNonFinite || h2.status == LookupStatus::kNonFinite ||
               !finite(observation.pose)) {
      rejection = reason::kNonFinitePose;
    }
    if (rejection) {
      ++out.rejected[rejection];
      continue;
    }
    const auto scale = [](double alpha) { return (1.0 - alpha) * (1.0 - alpha) + alpha * alpha; };
    out.samples.push_back({observation.t_s, h1.T, h2.T, observation.pose, scale(h1.alpha), scale(h2.alpha)});
  }
  return out;
}

SampleSet build_samples(const Dataset& dataset, const SampleOptions& options) {
  return build_samples(dataset.controller_1, dataset.controller_2, dataset.target_in_camera, dataset.images,
                       options);
}

}  // namespace camstick::handeye
