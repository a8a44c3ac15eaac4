#pragma once
/// The IMU-aided camera filter ("imu-eskf"): an error-state Kalman filter whose state is
/// the pose, velocity and IMU biases of one IMU on the stick (imu_navigation.h),
/// propagated by IMU samples (update_imu) and corrected by the camera-pose measurements
/// the controllers give (update). The camera pose is T_W_C = T_W_I T_I_C, with T_C_I
/// given by the caller (the hand-eye transform for a controller's IMU, the identity for
/// one beside the camera).
///
/// Which IMU: when both controllers' IMUs (devices 1 and 2) have sent a sample by the
/// first pose measurement, the state follows one virtual IMU V at the midpoint of the
/// two, with the axes of the first (midpoint_imu_sample): two independent IMUs halve the
/// noise variance, so V's noise densities, bias walks and initial biases are
/// FusionOptions::imu divided by sqrt(2). V's sample is renewed with every controller IMU
/// sample, from it and the other IMU's newest one (for IMUs of one rate and clock, the
/// pair of each stamp is what propagates the state). When the other IMU has sent nothing
/// for kPairWindow_s, the sample comes from one IMU alone, moved to V (moved_imu_sample),
/// with more noise than V's model assumes until the other IMU is back. Otherwise (one IMU
/// only) it uses the IMU of the first device whose sample it gets, and samples of other
/// IMUs are ignored (update_imu returns false). Before the first IMU sample it cannot
/// place the camera and does not initialise; 500 pose samples without any IMU sample are
/// an InputError (a stream without IMU cannot drive it). IMU noise densities:
/// FusionOptions::imu (SI units, see imu_navigation.h).
#include <array>
#include <optional>

#include "core/fusion/filter.h"
#include "core/fusion/imu_navigation.h"
#include "core/fusion/options.h"

namespace camstick::fusion {

/// The sample of a virtual IMU V at the midpoint of IMUs 1 and 2 on one rigid body, with
/// the axes of IMU 1 (T_C_V: T_C_I1's rotation, the mean of the two origins; m): the mean
/// of both gyros (rad/s) and of both accelerometers (m/s^2), each rotated into V's axes.
/// Exact on a rigid body: the angular rate is the same everywhere and the specific force
/// is affine in the position on the body. Stamp and device of `first`.
ImuSample midpoint_imu_sample(const ImuSample& first, const ImuSample& second, const Pose& T_C_I1, const Pose& T_C_I2);

/// One IMU's sample moved to the frame V of the same rigid body: the gyro rotated into
/// V's axes, the accelerometer rotated and moved by the centripetal term w x (w x r)
/// (r from the IMU to V, m); the angular-acceleration term is neglected (it needs the
/// derivative of the gyro), an error of |alpha| |r| (m/s^2).
ImuSample moved_imu_sample(const ImuSample& sample, const Pose& T_C_I, const Pose& T_C_V);

class ImuEskf : public PoseFilter {
 public:
  /// Longest age (s) of the other controller IMU's newest sample for V's sample to use it.
  static constexpr double kPairWindow_s = 0.005;

  explicit ImuEskf(const FusionOptions& options);

  std::string name() const override { return "imu-eskf"; }
  bool initialized() const override { return nav_.initialized(); }
  double time_s() const override { return t_s_; }
  void predict(double t_s) override;
  UpdateOutcome update(const CameraMeasurement& z) override;
  CameraEstimate estimate(double t_s) const override;
  bool update_imu(const ImuSample& sample, const Pose& T_C_I) override;
  bool uses_imu() const override { return true; }
  void reset() override;
  std::unique_ptr<PoseFilter> clone() const override { return std::make_unique<ImuEskf>(*this); }
  void assign(const PoseFilter& other) override { *this = static_cast<const ImuEskf&>(other); }

  const ImuNavigation& navigation() const { return nav_; }
  /// True once the state follows the virtual IMU of both controllers.
  bool uses_both_controller_imus() const { return paired_; }

 private:
  /// The noise of the IMU the state follows: one IMU's, or the virtual pair's.
  ImuNoise state_noise() const;
  void hold(const ImuSample& sample);
  /// V's sample after controller IMU sample `device` (1 or 2) arrived.
  ImuSample virtual_sample(int device) const;

  ImuNoise noise_;
  ImuNavigation nav_;
  double gate_threshold_;
  std::optional<int> imu_device_;  ///< one-IMU mode: the device used
  bool paired_ = false;            ///< both controller IMUs, as the virtual IMU V
  std::array<std::optional<ImuSample>, 2> latest_;                    ///< newest of device 1 and 2
  std::array<Pose, 2> T_C_H_ = {Pose::Identity(), Pose::Identity()};  ///< their mountings
  Pose T_C_V_ = Pose::Identity();  ///< V in the camera frame (paired mode)
  Pose T_I_C_ = Pose::Identity();  ///< the state's IMU (a device, or V) to the camera
  std::optional<ImuSample> last_imu_;  ///< the sample the state's IMU holds
  double t_s_ = 0.0;
  static constexpr long kMaxPosesWithoutImu = 500;
  long poses_without_imu_ = 0;
};

}  // namespace camstick::fusion
