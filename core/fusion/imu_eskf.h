#pragma once
/// The IMU-aided camera filter ("imu-eskf"): an error-state Kalman filter whose state is
/// the pose, velocity and IMU biases of one IMU on the stick (imu_navigation.h),
/// propagated by IMU samples (update_imu) and corrected by the camera-pose measurements
/// the controllers give (update). The camera pose is T_W_C = T_W_I T_I_C, with T_C_I
/// given by the caller (the hand-eye transform for a controller's IMU, the identity for
/// one beside the camera).
///
/// Which IMU: when two or more IMUs (the controllers' devices 1 and 2, the camera's
/// device 0) have sent a sample by the first pose measurement and still send then (their
/// newest at most kPairWindow_s older than the newest of all), the state follows one
/// virtual IMU V at the centroid of their origins, with the axes of the first of them in
/// the order 1, 2, 0 (combined_imu_sample): n independent IMUs of one model divide the
/// noise variance by n, so V's noise densities, bias walks and initial biases are
/// FusionOptions::imu divided by sqrt(n). V's sample is renewed with every sample of one
/// of them, from it and the others' newest ones (for IMUs of one rate and clock, the set
/// of each stamp is what propagates the state). An IMU that has sent nothing for
/// kPairWindow_s is left out of the mean, which is then moved from the centroid of the
/// rest to V (moved_imu_sample), with more noise than V's model assumes until it is
/// back; samples of a device that was not there at the first pose are ignored
/// (update_imu returns false). Otherwise (one IMU only) it uses the IMU of the first
/// device whose sample it gets, and samples of other IMUs after the first pose are
/// ignored (before it, they are kept for the first pose's choice). Before the first
/// IMU sample it cannot place the camera and does not initialise; 500 pose samples
/// without any IMU sample are an InputError (a stream without IMU cannot drive it). IMU
/// noise densities: FusionOptions::imu (SI units, see imu_navigation.h).
///
/// "imu-eskf-gm" (ImuEskfGm) is the same filter for a tracker whose pose error is
/// correlated in time, as eskf-gm is eskf's (eskf_gm.h): each controller's error of the
/// camera pose it gives is a 6-D Gauss-Markov state (ImuNavigationGm) of correlation time
/// ControllerNoise::correlation_time_s (s); a sample's covariance C is split into the white
/// part f C and the stationary (1 - f) C of its controller's error, f =
/// ControllerNoise::white_fraction. A controller's error starts at its first sample from
/// N(0, (1 - f) C), and the pose the filter starts from is correlated with the error of
/// the controller it came from. A filter that takes such an error as white (imu-eskf)
/// reports a covariance far below its error (E9).
#include <array>
#include <optional>
#include <span>
#include <utility>
#include <vector>

#include "core/fusion/filter.h"
#include "core/fusion/imu_navigation.h"
#include "core/fusion/options.h"

namespace camstick::fusion {

/// The sample of a virtual IMU V on the rigid body of IMUs i with mountings T_C_Ii (m),
/// from one sample of each taken at one instant: the mean of their gyros (rad/s) and of
/// their accelerometers (m/s^2), each rotated into V's axes. That is the IMU with V's
/// axes at the centroid of their origins, exactly on a rigid body (the angular rate is
/// the same everywhere, the specific force is affine in the position on the body); it is
/// then moved to V's origin (moved_imu_sample), nothing to move when V is at the
/// centroid. One sample alone is moved_imu_sample's. Stamp and device of the first.
ImuSample combined_imu_sample(std::span<const ImuSample> samples, std::span<const Pose> T_C_I, const Pose& T_C_V);

/// The centroid of the origins of mountings T_C_I (m, in C): V's origin.
Eigen::Vector3d centroid_of(std::span<const Pose> T_C_I);

/// One IMU's sample moved to the frame V of the same rigid body: the gyro rotated into
/// V's axes, the accelerometer rotated and moved by the centripetal term w x (w x r)
/// (r from the IMU to V, m); the angular-acceleration term is neglected (it needs the
/// derivative of the gyro), an error of |alpha| |r| (m/s^2).
ImuSample moved_imu_sample(const ImuSample& sample, const Pose& T_C_I, const Pose& T_C_V);

/// kErrorStates: 0 for imu-eskf, 2 (one per controller) for imu-eskf-gm.
template <int kErrorStates>
class BasicImuEskf : public CopyablePoseFilter<BasicImuEskf<kErrorStates>> {
 public:
  using Navigation = BasicImuNavigation<kErrorStates>;
  /// Longest age (s) of another IMU's newest sample for V's sample to use it.
  static constexpr double kPairWindow_s = 0.005;

  /// For imu-eskf-gm, InputError unless the options give the tracker's error a
  /// correlation time (require_correlated_error_model).
  explicit BasicImuEskf(const FusionOptions& options);

  std::string name() const override { return kErrorStates == 0 ? "imu-eskf" : "imu-eskf-gm"; }
  bool initialized() const override { return nav_.initialized(); }
  double time_s() const override { return t_s_; }
  void predict(double t_s) override;
  UpdateOutcome update(const CameraMeasurement& z) override;
  CameraEstimate estimate(double t_s) const override;
  bool update_imu(const ImuSample& sample, const Pose& T_C_I) override;
  void reset() override;

  const Navigation& navigation() const { return nav_; }
  /// The IMU frame the state follows (a device's, or V) to the camera: T_W_C = T_W_I T_I_C.
  const Pose& T_I_C() const { return T_I_C_; }
  /// Keeps the chain the RTS smoother runs back over in `transition` (rts_smoother.h),
  /// which must outlive the filter's use; null stops it. A copy of the filter writes to the same
  /// record: only one of them may run (the smoother's checkpoints are copies that never do).
  void record_transitions(typename Navigation::Transition* transition) { transition_ = transition; }
  /// The devices whose virtual IMU the state follows (in the order 1, 2, 0), or none.
  const std::vector<int>& combined_devices() const { return combined_; }

 private:
  /// The noise of the IMU the state follows: one IMU's, or the virtual one's.
  ImuNoise state_noise() const;
  void hold(const ImuSample& sample);
  /// V's sample after a sample of `device` (one of combined_) arrived.
  ImuSample virtual_sample(int device) const;
  /// Starts following V of every device whose newest sample is within kPairWindow_s of
  /// the newest of all, if two or more are; with one, follows that device alone.
  void combine_present_imus();
  /// Starts the state from measurement z (the IMU the state follows is chosen).
  void initialize(const CameraMeasurement& z);
  /// The white part of z's covariance and z's controller's error state (kNoError without
  /// error states); at that controller's first sample, its error state restarts.
  std::pair<Matrix6d, int> prepare_measurement(const CameraMeasurement& z);

  ImuNoise noise_;
  double tau_s_;           ///< correlation time of the error states (s)
  double white_fraction_;  ///< of a sample's covariance, with error states
  Navigation nav_;
  double gate_threshold_;
  std::optional<int> imu_device_;                   ///< one-IMU mode: the device used
  std::vector<int> combined_;                       ///< the devices of V (in the order 1, 2, 0), or none
  std::array<std::optional<ImuSample>, 3> latest_;  ///< newest sample of devices 0, 1, 2
  std::array<Pose, 3> T_C_I_ = {Pose::Identity(), Pose::Identity(), Pose::Identity()};  ///< their mountings
  Pose T_C_V_ = Pose::Identity();      ///< V in the camera frame (combined mode)
  Pose T_I_C_ = Pose::Identity();      ///< the state's IMU (a device, or V) to the camera
  std::optional<ImuSample> last_imu_;  ///< the sample the state's IMU holds
  double t_s_ = 0.0;
  static constexpr long kMaxPosesWithoutImu = 500;
  long poses_without_imu_ = 0;
  std::array<bool, kErrorStates> seen_{};                  ///< a sample of controller 1, 2 since the start
  typename Navigation::Transition* transition_ = nullptr;  ///< the smoother's record, or none
};

using ImuEskf = BasicImuEskf<0>;
using ImuEskfGm = BasicImuEskf<2>;

}  // namespace camstick::fusion
