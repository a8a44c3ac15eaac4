#pragma once
/// The part of the RTS smoother (rts_smoother.h) that does not depend on the filter: the
/// forward pass through the FilterDriver in the causal order (causal_order.h), one node
/// per distinct stamp, the backward pass over the nodes, and the answer at each query with
/// its validity. The smoother over the pose-only filters (rts_smoother.cpp) and the one
/// over the IMU-aided filters (imu_smoother.cpp) each give it their nodes:
///   Nodes(Filter&, size_t reserve)          hooks the filter, reserves the nodes
///   record(filter, measured, segment_start) after an event (one node per distinct stamp)
///   smooth_backward(filter)                 the backward pass (the filter is the model)
///   size(), t_s(k), measured(k), estimate(k, t_s)
/// Times in s.
#include <algorithm>
#include <limits>
#include <vector>

#include "core/errors.h"
#include "core/fusion/causal_order.h"
#include "core/fusion/filter_driver.h"
#include "core/fusion/plausibility.h"
#include "core/fusion/rts_smoother.h"

namespace camstick::fusion::smoother_pass {

/// The number of distinct stamps among the samples and the (sorted) query times: the
/// nodes a pass keeps, but for a second node at the stamp of a re-initialisation.
inline size_t distinct_stamps(const std::vector<PoseSample>& stream, const std::vector<PreparedSample>* prepared,
                              const std::vector<double>& query_times_s) {
  size_t count = 0;
  double last = std::numeric_limits<double>::quiet_NaN();
  const auto take = [&](double t_s) {
    if (!(t_s == last)) ++count;
    last = t_s;
  };
  visit_in_causal_order(
      stream, prepared, {}, query_times_s,
      [&](size_t i) {
        // A sample refused by the content check has no node.
        if (carries_time(stream[i], prepared ? &(*prepared)[i] : nullptr)) take(stream[i].t_s);
      },
      [](size_t) {}, [&](size_t q) { take(query_times_s[q]); });
  return count;
}

/// The smoother over `Filter` with nodes `Nodes`. `imu` goes to the filter through the
/// driver when its descriptor says it takes IMU samples; otherwise every one is counted as
/// received and not used, as fuse() does.
template <class Filter, class Nodes>
FusionRun smooth(const std::vector<PoseSample>& stream, const std::vector<PreparedSample>* prepared,
                 const std::vector<ImuSample>& imu, const std::vector<double>& query_times_s, const Pose& T_H1_C,
                 const Pose& T_H2_C, const FusionOptions& options, bool uses_imu) {
  if (!std::is_sorted(query_times_s.begin(), query_times_s.end())) {
    throw InputError("smoother: query times must not decrease");
  }
  Filter filter(options);
  const CameraMeasurementModel model(T_H1_C, T_H2_C, options.controller_noise);
  FilterDriver driver(filter, model, options);
  // One node per distinct stamp: reserving one per sample and query would claim three
  // times the memory for both controllers' samples sharing their stamps.
  Nodes nodes(filter, distinct_stamps(stream, prepared, query_times_s));
  // Node index answering each query (or none before the first measurement).
  std::vector<long> query_node(query_times_s.size(), -1);
  const auto answer = [&](size_t q) {
    if (!filter.initialized()) return;
    driver.advance(query_times_s[q]);
    nodes.record(filter, false, false);
    query_node[q] = static_cast<long>(nodes.size()) - 1;
  };
  const auto push = [&](size_t i) {
    const PushResult r = driver.push(stream[i], prepared ? &(*prepared)[i] : nullptr);
    if (r.used() || r.rejection == Rejection::kOutlier) {
      const bool segment_start = r.reinitialized || r.outcome.status == UpdateOutcome::Status::kInitialized;
      nodes.record(filter, !r.rejection, segment_start);
    }
  };
  static const std::vector<ImuSample> kNone;
  visit_in_causal_order(
      stream, prepared, uses_imu ? imu : kNone, query_times_s, push, [&](size_t i) { driver.push(imu[i]); }, answer);
  if (nodes.size() > 0) nodes.smooth_backward(filter);  // nothing accepted: every query stays invalid

  // Nearest accepted measurement before and after each node, for validity.
  const size_t n = nodes.size();
  std::vector<double> before(n), after(n);
  double last = -std::numeric_limits<double>::infinity();
  for (size_t k = 0; k < n; ++k) before[k] = last = nodes.measured(k) ? nodes.t_s(k) : last;
  last = std::numeric_limits<double>::infinity();
  for (size_t k = n; k-- > 0;) after[k] = last = nodes.measured(k) ? nodes.t_s(k) : last;

  FusionRun run;
  run.filter = smoother_name(filter.name());
  run.counters = driver.counters();
  run.imu_received = static_cast<long>(imu.size());
  run.imu_not_used = uses_imu ? driver.imu_not_used() : run.imu_received;
  run.estimates.reserve(query_times_s.size());
  for (size_t i = 0; i < query_times_s.size(); ++i) {
    CameraEstimate e;
    e.t_s = query_times_s[i];
    const long k = query_node[i];
    if (k >= 0) {
      e = nodes.estimate(static_cast<size_t>(k), query_times_s[i]);
      const double gap = std::min(e.t_s - before[k], after[k] - e.t_s);
      if (!(gap <= options.timeout_s)) {
        e.valid = false;
        e.status = CameraEstimate::Status::kTimedOut;
      }
      apply_validity_bounds(e, options);
    }
    run.estimates.push_back(e);
  }
  return run;
}

}  // namespace camstick::fusion::smoother_pass
