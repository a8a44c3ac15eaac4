#include "core/fusion/dataset_fusion.h"

#include <fmt/format.h>

#include <algorithm>
#include <map>

#include "core/errors.h"
#include "core/fusion/filter_registry.h"
#include "core/fusion/offline_fusion.h"
#include "core/fusion/plausibility.h"
#include "core/fusion/rts_smoother.h"
#include "core/io/counts_text.h"

namespace camstick::fusion {

namespace {

std::string controller_file(const Dataset& dataset, int device) {
  return (dataset.directory / fmt::format("tracking/controller_{}.tum", device)).string();
}

/// The file a controller's fused samples came from.
std::string source_file(const Dataset& dataset, int device, bool optical_fixes) {
  return optical_fixes ? (dataset.directory / fmt::format("tracking/optical_{}.csv", device)).string()
                       : controller_file(dataset, device);
}

void check_before_fusing(const Dataset& dataset, const std::vector<PoseSample>& stream,
                         const CalibrationFile& calibration, const FusionOptions& options,
                         const std::string& calibration_name) {
  for (int device = 1; device <= 2; ++device) {
    if ((device == 1 ? dataset.controller_1 : dataset.controller_2).empty()) {
      throw InputError(controller_file(dataset, device) +
                       ": no samples (expected the controller's poses; fusing one controller would hide it)");
    }
  }
  const std::vector<double> tracking = tracking_stamps(stream);  // a refused sample's stamp says nothing
  if (!dataset.images.empty() && !tracking.empty()) {
    const double t0 = tracking.front(), t1 = tracking.back();
    const double i0 = dataset.images.front().t_s, i1 = dataset.images.back().t_s;
    if (i1 < t0 || i0 > t1) {
      throw InputError(fmt::format(
          "{}: image stamps {:.6f}..{:.6f} s never overlap the tracking stamps {:.6f}..{:.6f} s of {} (expected one "
          "clock; check the time offset)",
          (dataset.directory / "images/images.csv").string(), i0, i1, t0, t1,
          (dataset.directory / "tracking").string()));
    }
  }
  check_calibration_against_data(stream, calibration.T_H1_C, calibration.T_H2_C, options, calibration_name,
                                 dataset.directory.string());
}

void check_after_fusing(const Dataset& dataset, const FusionCounters& counters, const FilterDescriptor& filter,
                        bool optical_fixes) {
  // Both are named when both are unused: one bad controller leaves the other unconfirmed.
  // A single-controller baseline leaves the other one unused by design.
  std::vector<std::string> unused;
  for (int device = 1; device <= 2; ++device) {
    if (filter.single_device != 0 && filter.single_device != device) continue;
    const long received = counters.received_by_device[device - 1];
    if (received > 0 && counters.accepted_by_device[device - 1] == 0) {
      unused.push_back(
          fmt::format("{}: none of its {} samples was used", source_file(dataset, device, optical_fixes), received));
    }
  }
  if (unused.empty()) return;
  // The reasons that refused something: the error's one line names what went wrong.
  std::map<std::string, long> refused = counters.rejected_by_reason();
  std::erase_if(refused, [](const auto& entry) { return entry.second == 0; });
  throw InputError(fmt::format("{} (rejected: {}; expected controllers the filter can trust)", fmt::join(unused, "; "),
                               io::counts_text(refused)));
}

}  // namespace

DatasetFusion fuse_dataset(const Dataset& dataset, const CalibrationFile& calibration, const FusionOptions& options,
                           const std::string& filter_name, bool smooth, const std::string& calibration_name) {
  // An unknown name, or one the smoother cannot run over, is bad input before any work.
  if (smooth && !filter_descriptor(filter_name).smoother) {
    throw InputError(fmt::format("--smooth runs the RTS smoother over {}; it cannot smooth '{}'",
                                 fmt::join(smoothable_filters(), " or "), filter_name));
  }
  make_filter(filter_name, options);  // InputError for options the filter cannot run with
  const FusionInput input = fusion_input(dataset, filter_name, options);
  check_before_fusing(dataset, input.stream, calibration, input.options, calibration_name);
  std::vector<double> image_stamps_s;
  image_stamps_s.reserve(dataset.images.size());
  for (const ImageStamp& image : dataset.images) image_stamps_s.push_back(image.t_s);
  DatasetFusion out =
      fuse_at_tracking_and_images(input.stream, dataset.imu_stream(), image_stamps_s, calibration.T_H1_C,
                                  calibration.T_H2_C, input.options, filter_name, smooth);
  out.pose_source = input.source();
  check_after_fusing(dataset, out.counters, filter_descriptor(filter_name), input.optical_fixes);
  return out;
}

FusionInput fusion_input(const Dataset& dataset, const std::string& filter_name, const FusionOptions& options) {
  FusionInput input;
  input.options = options;
  if (!filter_descriptor(filter_name).uses_imu || dataset.optical_fixes.empty()) {
    input.stream = dataset.pose_stream();
    return input;
  }
  for (int device = 1; device <= 2; ++device) {
    if (!dataset.optical_fixes.count(device)) {
      throw InputError(fmt::format(
          "{}: missing (expected the optical fixes of both controllers, as of controller {}: filter {} takes the "
          "IMU, which the other controller's poses already hold)",
          (dataset.directory / fmt::format("tracking/optical_{}.csv", device)).string(), 3 - device, filter_name));
    }
  }
  input.stream = dataset.optical_fix_stream();
  input.options.controller_noise.sample_covariance_scale = 1.0;
  input.optical_fixes = true;
  return input;
}

std::vector<double> tracking_stamps(const std::vector<PoseSample>& stream) {
  std::vector<double> stamps;
  stamps.reserve(stream.size());
  for (const PoseSample& s : stream) {
    if (carries_time(s) && (stamps.empty() || s.t_s > stamps.back())) stamps.push_back(s.t_s);
  }
  return stamps;
}

DatasetFusion fuse_at_tracking_and_images(const std::vector<PoseSample>& stream, const std::vector<ImuSample>& imu,
                                          const std::vector<double>& image_stamps_s, const Pose& T_H1_C,
                                          const Pose& T_H2_C, const FusionOptions& options,
                                          const std::string& filter_name, bool smooth) {
  const std::vector<double> tracking = tracking_stamps(stream);
  // One run answers both sets of queries, merged in time order; each answer goes back
  // to its place (tracking stamp k or image k).
  struct Query {
    double t_s;
    bool image;
    size_t index;
  };
  std::vector<Query> queries;
  queries.reserve(tracking.size() + image_stamps_s.size());
  for (size_t k = 0; k < tracking.size(); ++k) queries.push_back({tracking[k], false, k});
  for (size_t k = 0; k < image_stamps_s.size(); ++k) queries.push_back({image_stamps_s[k], true, k});
  std::stable_sort(queries.begin(), queries.end(), [](const Query& a, const Query& b) { return a.t_s < b.t_s; });
  std::vector<double> times;
  times.reserve(queries.size());
  for (const Query& q : queries) times.push_back(q.t_s);
  const FusionRun run = run_estimator({filter_name, smooth}, stream, imu, times, T_H1_C, T_H2_C, options);
  DatasetFusion out;
  out.filter = run.filter;
  out.counters = run.counters;
  out.imu_received = run.imu_received;
  out.imu_not_used = run.imu_not_used;
  out.at_tracking.resize(tracking.size());
  out.at_images.resize(image_stamps_s.size());
  for (size_t q = 0; q < queries.size(); ++q) {
    (queries[q].image ? out.at_images : out.at_tracking)[queries[q].index] = run.estimates[q];
  }
  return out;
}

Trajectory valid_trajectory(const std::vector<CameraEstimate>& estimates) {
  Trajectory out;
  for (const CameraEstimate& e : estimates) {
    if (e.valid) out.push_back({e.t_s, e.T_W_C});
  }
  return out;
}

}  // namespace camstick::fusion
