#include "drivers/live/live_fusion.h"

#include <fmt/format.h>

#include <utility>

#include "core/fusion/filter_registry.h"
#include "core/io/tum.h"

namespace camstick::drivers {

LiveFusion::LiveFusion(const NodeConfig& config, const std::optional<CalibrationFile>& calibration) : config_(config) {
  if (calibration) {
    fusion_ = std::make_unique<fusion::StreamingFusion>(fusion::make_filter(config.filter, config.fusion),
                                                        calibration->T_H1_C, calibration->T_H2_C, config.fusion);
  }
}

const fusion::FusionCounters& LiveFusion::counters() const { return fusion_ ? fusion_->counters() : no_counters_; }

std::optional<fusion::CameraEstimate> LiveFusion::on_sample(const PoseSample& sample) {
  if (sample.device == 1 || sample.device == 2) ++received_[sample.device - 1];
  if (!fusion_) return std::nullopt;
  // The images due before it (core/fusion/causal_order.h: none for a sample the content
  // check refuses, which is counted by the fusion and changes nothing else, as offline).
  pending_.before_sample(sample, nullptr, [this](size_t) { answer_next_pending(); });
  fusion_->push(sample);
  if (!fusion::carries_time(sample)) return std::nullopt;
  if (!(sample.t_s >= newest_s_)) return std::nullopt;  // older (or NaN) stamp: `fuse` has no query there
  if (sample.t_s > newest_s_) close_stamp();
  newest_s_ = sample.t_s;
  const fusion::CameraEstimate estimate = fusion_->estimate(sample.t_s);
  last_status_ = fusion::to_string(estimate.status);
  if (!open_stamp_) (estimate.valid ? estimates_valid_ : estimates_invalid_) += 1;
  else if (open_stamp_->valid != estimate.valid) {
    // The second message of a stamp replaces the first one's answer in the counts.
    (open_stamp_->valid ? estimates_valid_ : estimates_invalid_) -= 1;
    (estimate.valid ? estimates_valid_ : estimates_invalid_) += 1;
  }
  open_stamp_ = estimate;
  return estimate;
}

bool LiveFusion::on_imu(const ImuSample& sample) {
  ++imu_received_;
  if (!fusion_) return false;
  pending_.before_imu(sample.t_s, [this](size_t) { answer_next_pending(); });
  return fusion_->push(sample);
}

void LiveFusion::close_stamp() {
  if (open_stamp_ && open_stamp_->valid) {
    const std::string text = io::format_tum({{open_stamp_->t_s, open_stamp_->T_W_C}});
    tum_lines_ += text.substr(text.find('\n') + 1);  // without the column header
  }
  open_stamp_.reset();
}

void LiveFusion::on_image(double stamp_s) {
  ++images_received_;
  if (!(stamp_s > newest_image_s_)) {
    ++images_refused_;  // images.csv needs strictly increasing stamps
    return;
  }
  newest_image_s_ = stamp_s;
  const ImageStamp image{stamp_s, fmt::format("{:06d}.png", images_received_ - images_refused_ - 1)};
  // An image that arrives after a sample stamped after it is answered at once, from the
  // kept past states; without calibration every image waits (answered invalid at finish).
  if (fusion_ && stamp_s - config_.time_offset_s < newest_s_) {
    answer(image);
    return;
  }
  pending_images_.push_back(image);
  pending_.add(stamp_s - config_.time_offset_s);
}

void LiveFusion::answer_next_pending() {
  // The rule releases the waiting images one by one, in the order they came.
  answer(pending_images_.front());
  pending_images_.pop_front();
}

void LiveFusion::answer(const ImageStamp& image) {
  fusion::CameraEstimate estimate;
  estimate.t_s = image.t_s - config_.time_offset_s;
  if (fusion_) estimate = fusion_->estimate(image.t_s - config_.time_offset_s);
  images_valid_ += estimate.valid ? 1 : 0;
  answered_images_.push_back(image);
  image_estimates_.push_back(estimate);
  const std::string text = fusion::format_groundtruth_csv({image}, {estimate});
  csv_rows_ += text.substr(text.find('\n') + 1);
}

void LiveFusion::finish() {
  pending_.finish([this](size_t) { answer_next_pending(); });
  close_stamp();
}

std::string LiveFusion::take_tum_lines() { return std::exchange(tum_lines_, {}); }
std::string LiveFusion::take_csv_rows() { return std::exchange(csv_rows_, {}); }

std::string LiveFusion::csv_header() {
  const std::string text = fusion::format_groundtruth_csv({}, {});
  return text;
}

}  // namespace camstick::drivers
