#pragma once
/// Feeds controller samples into one PoseFilter with the checks a live filter needs,
/// shared by the streaming fusion and the smoother: content and order checks (counted by
/// reason), conversion to a camera measurement through the hand-eye transform, predict
/// and update, outlier counting, and re-initialisation when every measurement for
/// reinitialize_after_s was gated (then the state, not the data, is wrong).
/// The plausibility rules live here so that every filter gets them (plausibility.h):
/// - a filter without its own gate (its descriptor's gates_itself false, filter_registry.h:
///   paper-ukf, rl-ukf, the baselines, any new filter) is gated by the driver: chi-square
///   (eskf.gate_probability, 6 dof) on the innovation against its estimate, with room for
///   the motion since the last accepted sample (max_speed_m_s, max_angular_speed_rad_s);
/// - every sample must be continuous with the same controller's previous one: within
///   the gate of their two noises plus the motion max_speed_m_s / max_angular_speed_rad_s
///   allow in the time between them (a tracker's jump is refused whatever the filter's
///   covariance, which may be wide after a gap);
/// - a refused sample starts a streak of outliers that only the other controller's
///   agreement ends;
/// - initialising, resuming after timeout_s without an accepted measurement, and
///   re-initialising all need the other controller's camera pose within
///   agreement_window_s agreeing with the sample within the gate (else "unconfirmed", or
///   "outlier" for a refused re-initialisation): one controller alone never restarts it.
#include <array>
#include <optional>

#include "core/fusion/camera_measurement.h"
#include "core/fusion/filter.h"
#include "core/fusion/options.h"
#include "core/fusion/sample_check.h"

namespace camstick::fusion {

struct PreparedSample;  // prepared_stream.h

/// What happened to one pushed sample.
struct PushResult {
  std::optional<Rejection> rejection;  ///< set when the sample was refused
  UpdateOutcome outcome;               ///< the filter's answer when it got the sample
  bool reinitialized = false;          ///< the filter restarted from this sample
  bool used() const { return !rejection && outcome.status != UpdateOutcome::Status::kNotUsed; }
};

class FilterDriver {
 public:
  /// The filter and model must outlive the driver. A copy drives the same filter and
  /// model and starts from this one's memory of the samples (order, continuity, streaks,
  /// counters): with a copy of the filter, it resumes a run from where this one stands (the
  /// smoother's checkpoints, rts_smoother.h).
  FilterDriver(PoseFilter& filter, const CameraMeasurementModel& model, const FusionOptions& options);

  /// `prepared`: the sample's entry in a PreparedStream of the samples being pushed, to
  /// skip the work it holds (the same decisions as without it); or null.
  PushResult push(const PoseSample& sample, const PreparedSample* prepared = nullptr);
  /// An IMU sample (device 0 beside the camera, 1 or 2 on a controller), in time order
  /// with the pose samples: predicts the filter to its stamp and gives it the sample with
  /// the IMU's mounting T_C_I (the inverse of the device's hand-eye transform, the
  /// identity for device 0). Every sample but a used one is counted in imu_not_used().
  enum class ImuPush {
    kRefused,  ///< the filter never saw it: out of order, no such device, or a filter without IMU input
    kNotUsed,  ///< the filter was predicted to it and did not use it (PoseFilter::update_imu)
    kUsed,
  };
  ImuPush push(const ImuSample& sample);
  long imu_not_used() const { return imu_not_used_; }
  /// Predicts the filter to t_s (a query time) when t_s is later than its state; later
  /// samples stamped before t_s are then out of order.
  void advance(double t_s);

  /// Stamp of the last measurement the filter used (s); -infinity before the first.
  double last_accepted_s() const { return last_accepted_s_; }
  const FusionCounters& counters() const { return counters_; }

 private:
  bool confirmed_by_other(const CameraMeasurement& z) const;
  bool passes_driver_gate(const CameraMeasurement& z) const;
  bool continuous_with_previous(const PoseSample& sample) const;

  PoseFilter& filter_;
  const CameraMeasurementModel& model_;
  FusionOptions options_;
  OrderCheck order_;
  FusionCounters counters_;
  double last_accepted_s_ = -1e300;
  std::optional<double> first_gated_s_;  ///< first outlier since the last accepted sample
  double gate_threshold_;
  bool holds_last_measurement_ = false;  ///< a baseline (filter_registry.h FilterRole::kBaseline)
  bool filter_gates_itself_ = false;     ///< its own gate is on: the driver's is not applied
  bool uses_imu_ = false;                ///< its descriptor says it takes IMU samples
  long imu_not_used_ = 0;
  Matrix6d default_covariance_;                               ///< the profile's, for samples without their own
  std::array<std::optional<CameraMeasurement>, 2> latest_;    ///< newest admitted measurement per controller
  std::array<std::optional<PoseSample>, 2> previous_sample_;  ///< newest admitted sample per controller
  /// Its position in the prepared stream (-1 before the first; kNotPrepared when it came
  /// without an entry, so that no prepared continuity is taken against it).
  static constexpr long kNotPrepared = -2;
  std::array<long, 2> previous_index_{-1, -1};
};

}  // namespace camstick::fusion
