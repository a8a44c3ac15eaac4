#pragma once
/// A recorded (or simulated) pose stream through a causal filter, answering queries at
/// given times as a live run would, in the order of the causal ordering rule
/// (causal_order.h): each query time t is answered once every sample stamped at or before t
/// has been pushed (and before any later one), so the answer uses exactly the data up to t;
/// a sample the content check refuses carries no time: the answers are those of the stream
/// without it, and only the counters see it. The library call behind `camstick fuse` and
/// the experiments.
#include <string>
#include <vector>

#include "core/fusion/prepared_stream.h"
#include "core/fusion/rts_smoother.h"

namespace camstick::fusion {

/// Runs filter `filter_name` (filter_registry.h) over `stream` (arrival order) and returns
/// the camera pose at each of the non-decreasing `query_times_s` (InputError otherwise).
FusionRun fuse(const std::vector<PoseSample>& stream, const std::vector<double>& query_times_s, const Pose& T_H1_C,
               const Pose& T_H2_C, const FusionOptions& options, const std::string& filter_name);

/// The same with IMU samples (time order, any devices; see StreamingFusion::push) merged
/// into the stream by stamp, an IMU sample before a pose sample at the same stamp: for
/// the filters that take IMU samples (imu-eskf, imu-eskf-gm: filter_registry.h uses_imu);
/// the other filters ignore them.
FusionRun fuse(const std::vector<PoseSample>& stream, const std::vector<ImuSample>& imu,
               const std::vector<double>& query_times_s, const Pose& T_H1_C, const Pose& T_H2_C,
               const FusionOptions& options, const std::string& filter_name);

/// The same over a stream prepared once for several runs (prepared_stream.h), with the
/// same results bit for bit; std::invalid_argument when `options` or the transforms are
/// not those it was prepared with (PreparedStream::require_made_for).
FusionRun fuse(const PreparedStream& stream, const std::vector<ImuSample>& imu,
               const std::vector<double>& query_times_s, const Pose& T_H1_C, const Pose& T_H2_C,
               const FusionOptions& options, const std::string& filter_name);

/// fuse() over the estimator's filter, or smooth() (rts_smoother.h) over it when the
/// estimator is smoothed: the run behind every estimator name of the reports.
FusionRun run_estimator(const Estimator& estimator, const std::vector<PoseSample>& stream,
                        const std::vector<ImuSample>& imu, const std::vector<double>& query_times_s, const Pose& T_H1_C,
                        const Pose& T_H2_C, const FusionOptions& options);

}  // namespace camstick::fusion
