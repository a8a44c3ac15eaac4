#pragma once
/// Hand-eye calibration samples: the two controller poses T_W_H1, T_W_H2 and the target
/// in the camera T_C_B at one image time. The tracking streams run faster than the
/// camera, so the controller poses are interpolated at the image stamp (linear
/// translation, slerp rotation) between the two neighbouring tracking samples. An image
/// is rejected, and counted by reason, when a neighbour is missing, when the neighbours
/// are too far apart in time, or when a pose is not finite. Times in s, poses in m.
#include <map>
#include <string>
#include <vector>

#include "core/io/dataset.h"

namespace camstick::handeye {

/// One calibration sample at image time t_s (s).
struct HandEyeSample {
  double t_s = 0.0;
  Pose T_W_H1 = Pose::Identity();  ///< controller 1 in the world, interpolated (m)
  Pose T_W_H2 = Pose::Identity();  ///< controller 2 in the world, interpolated (m)
  Pose T_C_B = Pose::Identity();   ///< target in the camera, as measured (m)
  /// Noise variance of each interpolated controller pose relative to one tracking
  /// sample's, (1 - alpha)^2 + alpha^2 for independent noise on the neighbours (1 at a
  /// tracking stamp); the joint refinement weights with it.
  double variance_scale_H1 = 1.0, variance_scale_H2 = 1.0;
};

struct SampleOptions {
  /// Largest time between the two tracking samples around an image (s). At 250 Hz the
  /// neighbours are 4 ms apart; 20 ms still interpolates a hand-held motion (< 1 rad/s,
  /// < 0.2 m/s) to well under the tracker's noise, while a longer gap means lost tracking.
  double max_tracking_gap_s = 0.02;
  /// Throws InputError naming the field when a value is out of range.
  void validate() const;
};

/// Rejection reasons, as counted in SampleSet::rejected and written to the calibration
/// file. "target_not_detected" counts images of images.csv without a T_C_B.
namespace reason {
inline constexpr const char* kTargetNotDetected = "target_not_detected";
inline constexpr const char* kNoTracking1 = "no_tracking_controller_1";
inline constexpr const char* kNoTracking2 = "no_tracking_controller_2";
inline constexpr const char* kTrackingGap1 = "tracking_gap_controller_1";
inline constexpr const char* kTrackingGap2 = "tracking_gap_controller_2";
inline constexpr const char* kNonFinitePose = "non_finite_pose";
}  // namespace reason

struct SampleSet {
  std::vector<HandEyeSample> samples;      ///< in time order
  std::map<std::string, long> rejected;    ///< reason -> images rejected for it
  long rejected_count() const;
};

/// Builds the samples from measured streams. `images` may be empty (then images without
/// a target are not counted); otherwise every image stamp without a T_C_B at the same
/// stamp (to 1 us) counts as target_not_detected. An image failing several checks is
/// counted once, under the first failing check in the order of `reason`.
SampleSet build_samples(const Trajectory& controller_1, const Trajectory& controller_2,
                        const Trajectory& target_in_camera, const std::vector<ImageStamp>& images,
                        const SampleOptions& options);

/// The same for a dataset directory's content.
SampleSet build_samples(const Dataset& dataset, const SampleOptions& options);

}  // namespace camstick::handeye
