#pragma once
/// The IMU-aided camera filter ("imu-eskf"): an error-state Kalman filter whose state is
/// the pose, velocity and IMU biases of one IMU on the stick (imu_navigation.h),
/// propagated by that IMU's samples (update_imu) and corrected by the camera-pose
/// measurements the controllers give (update). The camera pose is T_W_C = T_W_I T_I_C,
/// with T_C_I given by the caller (the hand-eye transform for a controller's IMU, the
/// identity for one beside the camera). It uses the IMU of the first device whose sample
/// it gets; samples of other IMUs are ignored (update_imu returns false). Before the
/// first IMU sample it cannot place the camera and does not initialise; 500 pose samples
/// without any IMU sample are an InputError (a stream without IMU cannot drive it).
/// IMU noise densities: FusionOptions::imu (SI units, see imu_navigation.h).
#include <optional>

#include "core/fusion/filter.h"
#include "core/fusion/imu_navigation.h"
#include "core/fusion/options.h"

namespace camstick::fusion {

class ImuEskf : public PoseFilter {
 public:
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

 private:
  ImuNoise noise_;
  ImuNavigation nav_;
  double gate_threshold_;
  std::optional<int> imu_device_;
  Pose T_I_C_ = Pose::Identity();
  std::optional<ImuSample> last_imu_;
  double t_s_ = 0.0;
  static constexpr long kMaxPosesWithoutImu = 500;
  long poses_without_imu_ = 0;
};

}  // namespace camstick::fusion
