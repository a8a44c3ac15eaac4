#pragma once
/// A dataset directory through the fusion, as `camstick fuse` runs it: the controllers'
/// pose stream with the calibration's hand-eye transforms (and the dataset's IMU streams
/// for a filter that takes them, filter_registry.h uses_imu), through one causal filter or
/// the RTS smoother, answered at every tracking stamp (the fused camera trajectory) and
/// at every image stamp (the ground truth per image, written as groundtruth_csv.h says).
#include <string>
#include <vector>

#include "core/fusion/groundtruth_csv.h"
#include "core/fusion/rts_smoother.h"
#include "core/io/calibration_file.h"
#include "core/io/dataset.h"

namespace camstick::fusion {

/// The pose samples a filter fuses from a dataset, and the options it fuses them with.
/// A filter that takes the IMU (filter_registry.h uses_imu) fuses the tracker's optical
/// fixes (tracking/optical_<d>.csv) when the dataset has them: the controllers' poses of a
/// tracker that fuses its IMU already hold the IMU samples the filter takes, which would
/// count them twice. The fixes come at the solver's covariance: sample_covariance_scale
/// (which allows for the correlation in time of a tracker's fused poses) is 1 for them.
/// Every other filter, and every dataset without fixes, fuses the controllers' poses.
struct FusionInput {
  std::vector<PoseSample> stream;  ///< arrival order
  FusionOptions options;
  bool optical_fixes = false;  ///< the stream is the optical fixes
  /// What the stream is, for outputs: "controller poses" or "optical fixes".
  const char* source() const { return optical_fixes ? "optical fixes" : "controller poses"; }
};

/// The input of filter `filter_name` (InputError for an unknown one) from `dataset` under
/// `options`; InputError naming the missing file when the dataset has the optical fixes
/// of one controller only (the other's poses would still hold its IMU).
FusionInput fusion_input(const Dataset& dataset, const std::string& filter_name, const FusionOptions& options);

struct DatasetFusion {
  std::string filter;                       ///< "eskf", "rts-eskf", ...
  std::string pose_source;                  ///< FusionInput::source() of what was fused
  std::vector<CameraEstimate> at_tracking;  ///< one per distinct tracking stamp
  std::vector<CameraEstimate> at_images;    ///< one per dataset.images entry
  FusionCounters counters;
  long imu_received = 0;  ///< the dataset's IMU samples given to the filter
  long imu_not_used = 0;  ///< of them, not used (every one, for a filter without IMU)
};

/// Fuses `dataset` (its fusion_input) with X_1, X_2 of `calibration` through
/// `filter_name`; `smooth` runs the RTS smoother over it (a smoothable filter,
/// filter_registry.h; InputError for another).
/// Before fusing, plausibility (InputError naming the file): both controller files hold
/// samples, the tracking and image clocks overlap (the message gives both ranges), and
/// the calibration fits the data (plausibility.h, named `calibration_name`). After it: a
/// controller that had samples of which the filter used none is an error too.
DatasetFusion fuse_dataset(const Dataset& dataset, const CalibrationFile& calibration, const FusionOptions& options,
                           const std::string& filter_name, bool smooth,
                           const std::string& calibration_name = "calibration");

/// The stamps the fused trajectory is answered at: each sample's stamp that carries time
/// (sample_check.h) and is later than the previous one, in s.
std::vector<double> tracking_stamps(const std::vector<PoseSample>& stream);

/// The run behind fuse_dataset without its checks: `stream` and `imu` (fuse()'s
/// arguments) through `filter_name`, or the smoother over it when `smooth`, answered in one run at
/// tracking_stamps(stream) and at `image_stamps_s` (s; at_images keeps their order).
DatasetFusion fuse_at_tracking_and_images(const std::vector<PoseSample>& stream, const std::vector<ImuSample>& imu,
                                          const std::vector<double>& image_stamps_s, const Pose& T_H1_C,
                                          const Pose& T_H2_C, const FusionOptions& options,
                                          const std::string& filter_name, bool smooth);

/// The valid estimates as a trajectory (for a TUM file).
Trajectory valid_trajectory(const std::vector<CameraEstimate>& estimates);

}  // namespace camstick::fusion
