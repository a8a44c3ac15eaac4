#pragma once
/// The interface every camera-pose filter implements (every entry of the filter table,
/// filter_registry.h: the baselines, the paper's UKF and its robot_localization form, the
/// error-state filters with and without IMU and correlated-error states), so that the
/// streaming fusion, `camstick fuse`, the experiments and the benchmarks drive them the same way:
///   predict(t) once per new stamp, update(z) for each camera measurement at that stamp,
///   estimate(t) for the camera pose T_W_C at any t >= time_s() (predicted on a copy).
/// Filters are value-like: clone() allocates once, assign() copies state without
/// allocating (for the history of the streaming fusion). Times in s.
#include <memory>
#include <string>

#include "core/fusion/camera_measurement.h"
#include "core/stream/imu_sample.h"

namespace camstick::fusion {

/// The camera pose of a filter at one time, with the covariance of a body-frame
/// perturbation [rho (m); phi (rad)]: T_W_C_true = T_W_C * exp(xi), xi ~ N(0, covariance).
struct CameraEstimate {
  double t_s = 0.0;
  Pose T_W_C = Pose::Identity();
  Matrix6d covariance = Matrix6d::Identity();
  /// False when the output must not be used: no measurement yet, or none accepted for
  /// longer than the timeout (see status).
  bool valid = false;
  /// kUncertain: the covariance is not finite or exceeds the bounds of FusionOptions.
  /// kImplausible: a filter without a gate of its own disagrees with the motion-model
  /// check every filter's pose passes (streaming_fusion.h).
  enum class Status {
    kValid,
    kNotInitialized,
    kTimedOut,
    kBeyondHistory,
    kUncertain,
    kImplausible
  } status = Status::kNotInitialized;
};

const char* to_string(CameraEstimate::Status status);

/// What update() did with a measurement.
struct UpdateOutcome {
  enum class Status { kInitialized, kAccepted, kGated, kNotUsed } status = Status::kAccepted;
  double mahalanobis2 = 0.0;  ///< squared Mahalanobis distance of the innovation (6 dof)
};

class PoseFilter {
 public:
  virtual ~PoseFilter() = default;
  /// Registry name ("paper-ukf", "eskf", ...).
  virtual std::string name() const = 0;
  virtual bool initialized() const = 0;
  /// Time of the state (s); meaningless before initialisation.
  virtual double time_s() const = 0;
  /// Propagates the state to t_s >= time_s(); a no-op before initialisation. A filter
  /// that diverges here is left uninitialised (the driver counts a divergence).
  virtual void predict(double t_s) = 0;
  /// Uses a measurement stamped time_s() (the caller predicted to it), or initialises the
  /// filter from it when not initialised.
  virtual UpdateOutcome update(const CameraMeasurement& z) = 0;
  /// The camera pose at t_s >= time_s(), without changing the state. `valid` and `status`
  /// are left to the caller (the filter does not know the timeout); they say kValid.
  virtual CameraEstimate estimate(double t_s) const = 0;
  /// Uses an IMU sample stamped >= time_s() (the caller predicted to it); T_C_I is the
  /// IMU's pose in the camera frame. Only a filter whose descriptor says uses_imu
  /// (filter_registry.h) is given one; the others ignore it and return false.
  virtual bool update_imu(const ImuSample& sample, const Pose& T_C_I) { return false; }
  /// Back to the uninitialised state.
  virtual void reset() = 0;
  virtual std::unique_ptr<PoseFilter> clone() const = 0;
  /// Copies the state of `other`, which must be of the same type; allocates nothing.
  virtual void assign(const PoseFilter& other) = 0;
};

/// clone() and assign() of a filter class `Derived` (which derives from this), written once.
template <class Derived>
class CopyablePoseFilter : public PoseFilter {
 public:
  std::unique_ptr<PoseFilter> clone() const override {
    return std::make_unique<Derived>(static_cast<const Derived&>(*this));
  }
  void assign(const PoseFilter& other) override { static_cast<Derived&>(*this) = static_cast<const Derived&>(other); }
};

/// The state time and initialised flag most filters keep, with the members of PoseFilter
/// that only read or clear them, and the readers of `Derived`'s state x_ and its error
/// covariance P_ (for the smoother and the tests; Derived befriends this class). Derived
/// implements name, predict, update and estimate.
template <class Derived>
class TimedPoseFilter : public CopyablePoseFilter<Derived> {
 public:
  bool initialized() const override { return initialized_; }
  double time_s() const override { return t_s_; }
  void reset() override { initialized_ = false; }
  const auto& state() const { return static_cast<const Derived&>(*this).x_; }
  const auto& covariance() const { return static_cast<const Derived&>(*this).P_; }

 protected:
  bool initialized_ = false;
  double t_s_ = 0.0;  ///< time of the state (s)
};

}  // namespace camstick::fusion
