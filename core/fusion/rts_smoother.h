#pragma once
/// Offline fixed-interval smoother: Rauch–Tung–Striebel over the error-state filter
/// (eskf.h, or eskf_gm.h with the tracker's correlated error as states), for the ground
/// truth of recorded datasets, where the future may be used.
/// A forward pass runs the filter through the FilterDriver (same checks, gating and
/// re-initialisation as live) and keeps its state and covariance at every sample stamp
/// and every query time; the backward pass combines each with the smoothed successor:
///   G = P_k F^T (F P_k F^T + Q)^-1,  x_k^s = x_k [+] G (x_{k+1}^s [-] f(x_k)),
///   P_k^s = P_k + G (P_{k+1}^s - P_{k+1|k}) G^T.
/// A re-initialisation starts an independent segment. An estimate is valid when an
/// accepted measurement lies within timeout_s before or after it. Memory: about 2 KB
/// per distinct stamp (70 MB for 140 s of two controllers at 250 Hz).
#include <string>
#include <vector>

#include "core/fusion/filter.h"
#include "core/fusion/options.h"
#include "core/fusion/prepared_stream.h"
#include "core/fusion/sample_check.h"
#include "core/stream/imu_sample.h"
#include "core/stream/pose_sample.h"

namespace camstick::fusion {

struct FusionRun {
  std::string filter;                     ///< name of the filter ("eskf", "rts-eskf", ...)
  std::vector<CameraEstimate> estimates;  ///< one per query time, in order
  FusionCounters counters;
  long imu_received = 0;  ///< IMU samples given to the run (offline fuse with an IMU stream)
  long imu_not_used = 0;  ///< of them, not used by the filter (filter.h's PoseFilter::update_imu)
};

/// Smooths `stream` (in arrival order; faults are counted like the live filter counts
/// them) and returns the camera pose at each of the non-decreasing `query_times_s`
/// (InputError otherwise). T_H1_C, T_H2_C: the hand-eye transforms (m).
FusionRun smooth(const std::vector<PoseSample>& stream, const std::vector<double>& query_times_s,
                 const Pose& T_H1_C, const Pose& T_H2_C, const FusionOptions& options);

/// The same over a stream prepared once for several runs (prepared_stream.h), with the
/// same results bit for bit; std::invalid_argument when `options` or the transforms are
/// not those it was prepared with.
FusionRun smooth(const PreparedStream& stream, const std::vector<double>& query_times_s, const Pose& T_H1_C,
                 const Pose& T_H2_C, const FusionOptions& options);

/// The filters the smoother runs over: "eskf", "eskf-gm".
const std::vector<std::string>& smoothable_filters();

/// The same over `filter_name`: "eskf" (the smoother above, "rts-eskf") or "eskf-gm"
/// (eskf_gm.h, for a tracker whose error is correlated in time: "rts-eskf-gm", about
/// 6.7 KB per distinct stamp); InputError for another. IMU samples are not used: the run
/// counts every one as received and not used, as fuse() does for a filter without IMU.
FusionRun smooth(const std::vector<PoseSample>& stream, const std::vector<ImuSample>& imu,
                 const std::vector<double>& query_times_s, const Pose& T_H1_C, const Pose& T_H2_C,
                 const FusionOptions& options, const std::string& filter_name = "eskf");

}  // namespace camstick::fusion
