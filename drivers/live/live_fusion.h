#pragma once
/// The transport-free heart of the live node: controller samples, IMU samples and image
/// stamps in the order the node hands them over (the connection merge's,
/// stamp_order_merge.h; images as they arrive) through StreamingFusion, strictly causally, with the answers that
/// `camstick fuse` gives on the same samples in the same order:
/// - a sample the content check refuses carries no time (sample_check.h): counted, and
///   neither answered nor answering an image;
/// - after every other sample whose stamp is not older than the newest one seen, the camera
///   estimate at that stamp (the node publishes it when valid; at a stamp shared by both
///   controllers the later message's answer supersedes the earlier one, as `fuse`'s
///   answer at that stamp uses both);
/// - an image stamped at or after the newest sample waits for the causal ordering rule
///   (core/fusion/causal_order.h, the one offline `fuse` follows): answered before the first
///   later sample or IMU sample is pushed, or at finish(); an image that arrives late is
///   answered at once from the kept past states. Either way the state used is the one
///   after every sample up to the image time, as offline.
/// Without a calibration nothing is fused; samples and images are still counted.
/// Its outputs are the text of camera.tum and groundtruth_per_image.csv, in
/// dataset_fusion.h's formats, handed out incrementally. Times: s since the node's origin.
#include <array>
#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/fusion/causal_order.h"
#include "core/fusion/dataset_fusion.h"
#include "core/fusion/streaming_fusion.h"
#include "core/io/calibration_file.h"
#include "core/io/dataset.h"
#include "drivers/live/node_config.h"

namespace camstick::drivers {

class LiveFusion {
 public:
  LiveFusion(const NodeConfig& config, const std::optional<CalibrationFile>& calibration);

  /// The estimate at the sample's stamp, when the stamp is not older than the newest one
  /// seen (nullopt for an older one, a sample the content check refuses, and without
  /// calibration).
  std::optional<fusion::CameraEstimate> on_sample(const PoseSample& sample);
  /// An IMU sample: the images stamped before it are answered first (as offline), then it
  /// goes to the filter (StreamingFusion::push); true when the filter used it.
  bool on_imu(const ImuSample& sample);
  /// An image stamped `stamp_s` (before subtracting the time offset).
  void on_image(double stamp_s);
  /// Answers every image still waiting and closes the trajectory.
  void finish();

  bool fusing() const { return fusion_ != nullptr; }
  /// Counters of the fusion (zeros without calibration).
  const fusion::FusionCounters& counters() const;
  long samples_received(int device) const { return received_[device == 1 ? 0 : 1]; }
  long images_received() const { return images_received_; }
  long imu_received() const { return imu_received_; }
  long imu_not_used() const { return fusion_ ? fusion_->imu_not_used() : imu_received_; }
  long images_refused() const { return images_refused_; }  ///< stamp not after the previous image's
  long images_answered() const { return static_cast<long>(answered_images_.size()); }
  long images_valid() const { return images_valid_; }
  long estimates_valid() const { return estimates_valid_; }
  long estimates_invalid() const { return estimates_invalid_; }
  /// The last answered estimate's status ("valid", "timed_out", ...).
  const char* last_status() const { return last_status_; }
  /// Stamp of the newest sample (s); -infinity before the first.
  double newest_sample_s() const { return newest_s_; }

  /// Text rows produced since the last call (TUM lines, CSV rows without header).
  std::string take_tum_lines();
  std::string take_csv_rows();
  static std::string csv_header();

  /// The complete answers so far, for tests and the HIL report.
  const std::vector<ImageStamp>& answered_images() const { return answered_images_; }
  const std::vector<fusion::CameraEstimate>& image_estimates() const { return image_estimates_; }

 private:
  void answer_next_pending();
  void answer(const ImageStamp& image);
  void close_stamp();

  NodeConfig config_;
  std::unique_ptr<fusion::StreamingFusion> fusion_;
  fusion::FusionCounters no_counters_;
  std::array<long, 2> received_{};
  long images_received_ = 0, images_refused_ = 0, images_valid_ = 0, imu_received_ = 0;
  long estimates_valid_ = 0, estimates_invalid_ = 0;
  const char* last_status_ = "not_initialized";
  double newest_s_ = -1e300;
  double newest_image_s_ = -1e300;
  std::deque<ImageStamp> pending_images_;  ///< waiting for a later sample, in stamp order
  fusion::CausalQueries pending_;          ///< their times (stamp - time offset), as the rule releases them
  std::vector<ImageStamp> answered_images_;
  std::vector<fusion::CameraEstimate> image_estimates_;
  std::optional<fusion::CameraEstimate> open_stamp_;  ///< newest stamp's answer, until a later stamp
  std::string tum_lines_, csv_rows_;
};

}  // namespace camstick::drivers
