#include "core/fusion/offline_fusion.h"

#include <algorithm>

#include "core/errors.h"
#include "core/fusion/causal_order.h"
#include "core/fusion/filter_registry.h"
#include "core/fusion/streaming_fusion.h"

namespace camstick::fusion {

FusionRun fuse(const std::vector<PoseSample>& stream, const std::vector<double>& query_times_s, const Pose& T_H1_C,
               const Pose& T_H2_C, const FusionOptions& options, const std::string& filter_name) {
  return fuse(stream, {}, query_times_s, T_H1_C, T_H2_C, options, filter_name);
}

namespace {

/// fuse() over `stream`, with `prepared` (one entry per sample) or without (null).
FusionRun run_offline(const std::vector<PoseSample>& stream, const std::vector<PreparedSample>* prepared,
                      const std::vector<ImuSample>& imu, const std::vector<double>& query_times_s, const Pose& T_H1_C,
                      const Pose& T_H2_C, const FusionOptions& options, const std::string& filter_name) {
  if (!std::is_sorted(query_times_s.begin(), query_times_s.end())) {
    throw InputError("fusion: query times must not decrease");
  }
  FusionOptions live = options;
  live.history_size = 0;  // queries come in order here; no past states are needed
  StreamingFusion fusion(make_filter(filter_name, live), T_H1_C, T_H2_C, live);
  FusionRun run;
  run.filter = filter_name;
  run.estimates.reserve(query_times_s.size());
  visit_in_causal_order(
      stream, prepared, imu, query_times_s,
      [&](size_t k) { fusion.push(stream[k], prepared ? &(*prepared)[k] : nullptr); },
      [&](size_t i) { fusion.push(imu[i]); },
      [&](size_t q) { run.estimates.push_back(fusion.estimate(query_times_s[q])); });
  run.counters = fusion.counters();
  run.imu_received = static_cast<long>(imu.size());
  run.imu_not_used = fusion.imu_not_used();
  return run;
}

}  // namespace

FusionRun fuse(const std::vector<PoseSample>& stream, const std::vector<ImuSample>& imu,
               const std::vector<double>& query_times_s, const Pose& T_H1_C, const Pose& T_H2_C,
               const FusionOptions& options, const std::string& filter_name) {
  return run_offline(stream, nullptr, imu, query_times_s, T_H1_C, T_H2_C, options, filter_name);
}

FusionRun fuse(const PreparedStream& stream, const std::vector<ImuSample>& imu,
               const std::vector<double>& query_times_s, const Pose& T_H1_C, const Pose& T_H2_C,
               const FusionOptions& options, const std::string& filter_name) {
  stream.require_made_for(T_H1_C, T_H2_C, options);
  return run_offline(stream.stream(), &stream.samples(), imu, query_times_s, T_H1_C, T_H2_C, options, filter_name);
}

FusionRun run_estimator(const Estimator& estimator, const std::vector<PoseSample>& stream,
                        const std::vector<ImuSample>& imu, const std::vector<double>& query_times_s, const Pose& T_H1_C,
                        const Pose& T_H2_C, const FusionOptions& options) {
  if (estimator.smoothed) return smooth(stream, imu, query_times_s, T_H1_C, T_H2_C, options, estimator.filter);
  return fuse(stream, imu, query_times_s, T_H1_C, T_H2_C, options, estimator.filter);
}

}  // namespace camstick::fusion
