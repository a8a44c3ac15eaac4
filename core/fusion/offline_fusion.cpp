#include "core/fusion/offline_fusion.h"

#include <algorithm>
#include <limits>

#include "core/errors.h"
#include "core/fusion/filter_registry.h"
#include "core/fusion/streaming_fusion.h"
#include "core/system/interrupt.h"

namespace camstick::fusion {

FusionRun fuse(const std::vector<PoseSample>& stream, const std::vector<double>& query_times_s,
               const Pose& T_H1_C, const Pose& T_H2_C, const FusionOptions& options,
               const std::string& filter_name) {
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
  size_t q = 0;
  const auto answer_queries_before = [&](double t_s) {
    for (; q < query_times_s.size() && query_times_s[q] < t_s; ++q) run.estimates.push_back(fusion.estimate(query_times_s[q]));
  };
  size_t next_imu = 0;
  const auto push_imu_until = [&](double t_s) {
    for (; next_imu < imu.size() && imu[next_imu].t_s <= t_s; ++next_imu) {
      answer_queries_before(imu[next_imu].t_s);
      fusion.push(imu[next_imu]);
    }
  };
  for (size_t k = 0; k < stream.size(); ++k) {
    if ((k + 1) % 1024 == 0) system::throw_if_interrupted();
    const PoseSample& sample = stream[k];
    const PreparedSample* entry = prepared ? &(*prepared)[k] : nullptr;
    if (carries_time(sample, entry)) {
      push_imu_until(sample.t_s);
      answer_queries_before(sample.t_s);
    }
    fusion.push(sample, entry);
  }
  push_imu_until(std::numeric_limits<double>::infinity());
  answer_queries_before(std::numeric_limits<double>::infinity());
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

}  // namespace camstick::fusion
