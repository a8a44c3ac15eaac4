#include "core/fusion/dataset_fusion.h"

#include <fmt/format.h>

#include <algorithm>

#include "core/errors.h"
#include "core/fusion/filter_registry.h"
#include "core/fusion/offline_fusion.h"

namespace camstick::fusion {

DatasetFusion fuse_dataset(const Dataset& dataset, const CalibrationFile& calibration, const FusionOptions& options,
                           const std::string& filter_name, bool smooth) {
  if (smooth && filter_name != kBestFilter) {
    throw InputError(fmt::format("--smooth runs the RTS smoother over '{}'; it cannot smooth '{}'", kBestFilter,
                                 filter_name));
  }
  make_filter(filter_name, options);  // InputError for an unknown name, before any work
  const std::vector<PoseSample> stream = dataset.pose_stream();
  std::vector<double> tracking;
  tracking.reserve(stream.size());
  for (const PoseSample& s : stream) {
    if (tracking.empty() || s.t_s > tracking.back()) tracking.push_back(s.t_s);
  }
  // One run answers both sets of queries, merged in time order; each answer goes back
  // to its place (tracking stamp k or image k).
  struct Query {
    double t_s;
    bool image;
    size_t index;
  };
  std::vector<Query> queries;
  queries.reserve(tracking.size() + dataset.images.size());
  for (size_t k = 0; k < tracking.size(); ++k) queries.push_back({tracking[k], false, k});
  for (size_t k = 0; k < dataset.images.size(); ++k) queries.push_back({dataset.images[k].t_s, true, k});
  std::stable_sort(queries.begin(), queries.end(), [](const Query& a, const Query& b) { return a.t_s < b.t_s; });
  std::vector<double> times;
  times.reserve(queries.size());
  for (const Query& q : queries) times.push_back(q.t_s);
  const FusionRun run = smooth ? fusion::smooth(stream, times, calibration.T_H1_C, calibration.T_H2_C, options)
                               : fuse(stream, times, calibration.T_H1_C, calibration.T_H2_C, options, filter_name);
  DatasetFusion out;
  out.filter = run.filter;
  out.counters = run.counters;
  out.at_tracking.resize(tracking.size());
  out.at_images.resize(dataset.images.size());
  for (size_t q = 0; q < queries.size(); ++q) {
    (queries[q].image ? out.at_images : out.at_tracking)[queries[q].index] = run.estimates[q];
  }
  return out;
}

std::string format_groundtruth_csv(const std::vector<ImageStamp>& images, const std::vector<CameraEstimate>& estimates) {
  if (images.size() != estimates.size()) throw std::invalid_argument("format_groundtruth_csv: one estimate per image");
  std::string out = "timestamp_s,image,tx,ty,tz,qx,qy,qz,qw";
  for (int r = 0; r < 6; ++r) {
    for (int c = 0; c < 6; ++c) out += fmt::format(",c{}{}", r, c);
  }
  out += ",valid,status\n";
  for (size_t k = 0; k < images.size(); ++k) {
    const CameraEstimate& e = estimates[k];
    out += fmt::format("{:.9f},{}", images[k].t_s, images[k].file);
    if (e.valid) {
      const Eigen::Quaterniond q(e.T_W_C.linear());
      const Eigen::Vector3d t = e.T_W_C.translation();
      out += fmt::format(",{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g}", t.x(), t.y(), t.z(), q.x(), q.y(),
                         q.z(), q.w());
      for (int r = 0; r < 6; ++r) {
        for (int c = 0; c < 6; ++c) out += fmt::format(",{:.17g}", e.covariance(r, c));
      }
    } else {
      for (int n = 0; n < 7 + 36; ++n) out += ",nan";
    }
    out += fmt::format(",{},{}\n", e.valid ? 1 : 0, to_string(e.status));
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
