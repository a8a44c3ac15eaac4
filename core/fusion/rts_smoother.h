#pragma once
/// Offline fixed-interval smoother: Rauch–Tung–Striebel over the error-state filters, for
/// the ground truth of recorded datasets, where the future may be used: over eskf (eskf.h)
/// or eskf-gm (eskf_gm.h, the tracker's correlated error as states), and over the
/// IMU-aided imu-eskf and imu-eskf-gm (imu_eskf.h), whose chain runs through every IMU
/// propagation step.
/// A forward pass runs the filter through the FilterDriver (same checks, gating and
/// re-initialisation as live, the IMU samples in the causal order of causal_order.h) and
/// keeps its state and covariance at every sample stamp and every query time; the
/// backward pass combines each with the smoothed successor:
///   G = P_k F^T P_{k+1|k}^-1,  x_k^s = x_k [+] G (x_{k+1}^s [-] x_{k+1|k}),
///   P_k^s = P_k + G (P_{k+1}^s - P_{k+1|k}) G^T,
/// with F, x_{k+1|k} = f(x_k) and P_{k+1|k} = F P_k F^T + Q recomputed from the model for
/// eskf and eskf-gm; for the IMU filters F is the product of the transitions of the IMU
/// steps between the two nodes and x_{k+1|k}, P_{k+1|k} the filter's own prediction,
/// both kept by the forward pass (imu_navigation.h Transition). A re-initialisation
/// starts an independent segment. An estimate is valid when an accepted measurement
/// lies within timeout_s before or after it. Memory: a node per distinct stamp is about
/// 2 KB over eskf, 6.7 KB over eskf-gm, 5.6 KB over imu-eskf and 18 KB over imu-eskf-gm
/// (the transition and the prediction are kept too), but the smoother holds the nodes of
/// one segment of K stamps at a time and a checkpoint of the forward pass per segment
/// (smoother_pass.h; K is FusionOptions::smoother_segment_stamps, by default the square
/// root of the N stamps), for a second forward pass over all segments but the last, with
/// the same answers bit for bit. Ten minutes of both controllers at 250 Hz (154,621
/// stamps with fuse --smooth's queries, 393 segments of 394; bench/smoother_memory_bench.cpp):
/// a peak of 2.9 MB of nodes and checkpoints over eskf (309 MB with every node in
/// memory), 7.4 MB over eskf-gm (1.04 GB), 6.2 MB over imu-eskf (915 MB) and 16 MB over
/// imu-eskf-gm (2.8 GB), in 10.7 s per hour of recording over eskf (9.1 with every node
/// in memory), 28 (25) over eskf-gm, 24 (18) over imu-eskf and 69 (61) over imu-eskf-gm
/// (the quietest of four runs on the shared 2-core machine; the others took up to 2x).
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
  std::string filter;                     ///< name of the estimator ("eskf", "rts-eskf", ...: Estimator)
  std::vector<CameraEstimate> estimates;  ///< one per query time, in order
  FusionCounters counters;
  long imu_received = 0;  ///< IMU samples given to the run (offline fuse with an IMU stream)
  long imu_not_used = 0;  ///< of them, not used by the filter (filter.h's PoseFilter::update_imu)
  /// A smoother's: the segments its backward pass ran over (options.h
  /// smoother_segment_stamps), and the peak memory of its nodes and checkpoints (bytes,
  /// from their types' sizes; the answers, one per query, come on top). 0 for a filter.
  long smoother_segments = 0;
  long smoother_peak_bytes = 0;
};

/// Smooths `stream` (in arrival order; faults are counted like the live filter counts
/// them) and returns the camera pose at each of the non-decreasing `query_times_s`
/// (InputError otherwise). T_H1_C, T_H2_C: the hand-eye transforms (m).
FusionRun smooth(const std::vector<PoseSample>& stream, const std::vector<double>& query_times_s, const Pose& T_H1_C,
                 const Pose& T_H2_C, const FusionOptions& options);

/// The same over a stream prepared once for several runs (prepared_stream.h), with the
/// same results bit for bit; std::invalid_argument when `options` or the transforms are
/// not those it was prepared with.
FusionRun smooth(const PreparedStream& stream, const std::vector<double>& query_times_s, const Pose& T_H1_C,
                 const Pose& T_H2_C, const FusionOptions& options);

/// The smoother over the filter type `Filter`, with `prepared` (one entry per sample of
/// `stream`) or without (null), and the IMU samples `imu` (time order; used by the IMU
/// filters, counted as received and not used by the others). Instantiated in
/// rts_smoother.cpp for Eskf and EskfGm (State, covariance(), propagate,
/// propagate_covariance, process_noise, boxplus, boxminus, to_estimate) and specialised
/// in imu_smoother.cpp for ImuEskf and ImuEskfGm; the entry of a smoothable filter in the
/// filter table (filter_registry.h) names it.
template <class Filter>
FusionRun smooth_over(const std::vector<PoseSample>& stream, const std::vector<PreparedSample>* prepared,
                      const std::vector<ImuSample>& imu, const std::vector<double>& query_times_s, const Pose& T_H1_C,
                      const Pose& T_H2_C, const FusionOptions& options);

template <int kErrorStates>
class BasicImuEskf;  // imu_eskf.h
template <>
FusionRun smooth_over<BasicImuEskf<0>>(const std::vector<PoseSample>& stream,
                                       const std::vector<PreparedSample>* prepared, const std::vector<ImuSample>& imu,
                                       const std::vector<double>& query_times_s, const Pose& T_H1_C, const Pose& T_H2_C,
                                       const FusionOptions& options);
template <>
FusionRun smooth_over<BasicImuEskf<2>>(const std::vector<PoseSample>& stream,
                                       const std::vector<PreparedSample>* prepared, const std::vector<ImuSample>& imu,
                                       const std::vector<double>& query_times_s, const Pose& T_H1_C, const Pose& T_H2_C,
                                       const FusionOptions& options);

/// The filters of the filter table the smoother runs over (those with a smoother), in its order.
std::vector<std::string> smoothable_filters();

/// The same over filter `filter_name` (a smoothable one, InputError for another): "eskf"
/// (the smoother above), "eskf-gm" (for a tracker whose error is correlated in time),
/// "imu-eskf" or "imu-eskf-gm" (with the IMU samples). The run is named
/// smoother_name(filter_name). A filter without IMU uses none of `imu`: the run counts
/// every one as received and not used, as fuse() does.
FusionRun smooth(const std::vector<PoseSample>& stream, const std::vector<ImuSample>& imu,
                 const std::vector<double>& query_times_s, const Pose& T_H1_C, const Pose& T_H2_C,
                 const FusionOptions& options, const std::string& filter_name = "eskf");

/// What the name of a smoothed run starts with.
inline const char* const kSmootherPrefix = "rts-";
/// The name of the smoother's run over `filter_name`: "rts-eskf" for "eskf".
std::string smoother_name(const std::string& filter_name);

/// An estimator of the reports: a filter, or the smoother over it.
struct Estimator {
  std::string filter;     ///< the filter (filter_registry.h)
  bool smoothed = false;  ///< the RTS smoother over it
  /// "rts-eskf-gm" -> {"eskf-gm", true}; "eskf" -> {"eskf", false}.
  static Estimator parse(const std::string& name);
  std::string name() const;  ///< the inverse of parse
};

}  // namespace camstick::fusion
