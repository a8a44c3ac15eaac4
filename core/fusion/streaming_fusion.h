#pragma once
/// The streaming fusion API that live drivers and recordings use alike: controller
/// samples (PoseSample) are pushed one by one in time order; the camera pose T_W_C with
/// its covariance can be asked for at any time, in particular at image stamps:
/// - at or after the newest sample: the filter's prediction to that time;
/// - before it (an image that arrives late): the prediction from the newest state at or
///   before that time, kept in a history of options.history_size states (one per accepted
///   pose sample or IMU sample);
/// - flagged invalid (status says why) before the first sample, further than
///   options.timeout_s from the last accepted measurement (the pose is then the bare
///   prediction: never use it), older than the history, or with a covariance that is not
///   finite or exceeds options.max_position_sigma_m / max_rotation_sigma_rad;
/// - flagged implausible, for a filter without a gate of its own (its descriptor's
///   gates_itself false: the baselines, paper-ukf, rl-ukf), when the reference filter
///   (kBestFilter, eskf, run on the same samples with its own gate) has no valid pose at
///   that time or disagrees with the filter's pose beyond the gate (agreement under the
///   sum of both covariances). Such filters hold or average measurements without a model
///   of the motion, so a controller's jump or ramp that passes the driver's gate moves
///   their pose by centimetres at millimetre sigmas; eskf refuses it. So every filter's
///   valid pose has passed the same motion-model check (docs/valid_pose.md).
/// Rejected samples are counted by reason (counters()).
#include <memory>
#include <vector>

#include "core/fusion/filter_driver.h"

namespace camstick::fusion {

class StreamingFusion {
 public:
  /// X_1 = T_H1_C and X_2 = T_H2_C are the hand-eye transforms (m).
  StreamingFusion(std::unique_ptr<PoseFilter> filter, const Pose& T_H1_C, const Pose& T_H2_C,
                  const FusionOptions& options);
  StreamingFusion(const StreamingFusion&) = delete;
  StreamingFusion& operator=(const StreamingFusion&) = delete;

  /// `prepared`: as for FilterDriver::push (offline runs over a PreparedStream).
  PushResult push(const PoseSample& sample, const PreparedSample* prepared = nullptr);
  /// An IMU sample (device 0 beside the camera, 1 or 2 on a controller), in time order
  /// with the pose samples. Returns false when it was not used: out of order, or a filter
  /// without IMU input (its descriptor's uses_imu; counted in imu_not_used()).
  bool push(const ImuSample& sample);
  long imu_not_used() const { return driver_.imu_not_used(); }
  /// The camera pose at t_s (s).
  CameraEstimate estimate(double t_s) const;

  const FusionCounters& counters() const { return driver_.counters(); }
  /// Whether this fusion checks its poses against the reference filter (see above).
  bool checked_against_reference() const { return reference_ != nullptr; }
  const PoseFilter& filter() const { return *filter_; }

 private:
  struct Snapshot {
    std::unique_ptr<PoseFilter> filter;
    double last_accepted_s = 0.0;
  };
  void remember();
  CameraEstimate checked(CameraEstimate e, double last_accepted_s) const;
  CameraEstimate plausible(CameraEstimate e) const;

  FusionOptions options_;
  std::unique_ptr<PoseFilter> filter_;
  CameraMeasurementModel model_;
  FilterDriver driver_;
  std::vector<Snapshot> history_;  ///< ring buffer, allocated once
  size_t history_next_ = 0, history_count_ = 0;
  double gate_threshold_;
  std::unique_ptr<StreamingFusion> reference_;  ///< the motion-model check; null for a filter with its own gate
};

}  // namespace camstick::fusion
