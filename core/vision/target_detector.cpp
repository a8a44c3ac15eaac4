#include "core/vision/target_detector.h"

#include <fmt/format.h>

#include "core/errors.h"
#include "core/vision/aruco_dictionary.h"

namespace camstick::vision {

void TargetDetectorOptions::validate(const std::string& context) const {
  detector.validate(context);
  edges.validate(context);
  board.validate(context);
}

TargetDetector::TargetDetector(const TargetModel& target, const FisheyeCamera& camera,
                               const TargetDetectorOptions& options)
    : target_(target), camera_(camera), options_(options), detector_(target.dictionary, options.detector) {
  target_.validate("target detector");
  camera_.validate("target detector");
  options_.validate("target detector");
  cells_ = marker_bits(target_.dictionary, target_.markers.front().id, "target detector").bits + 2;
}

FrameDetection TargetDetector::detect(const GrayImage& image, const std::string& source) const {
  if (image.width != camera_.width_px || image.height != camera_.height_px) {
    throw InputError(fmt::format("{}: image is {} x {} px but the camera intrinsics are for {} x {} px (expected "
                                 "images of the size the camera was calibrated at)",
                                 source, image.width, image.height, camera_.width_px, camera_.height_px));
  }
  FrameDetection out;
  for (const MarkerObservation& o : detector_.detect(image)) {
    if (target_.find(o.id)) out.markers.push_back(o);
  }
  out.markers = refine_corners_on_edges(image, out.markers, camera_, cells_, options_.edges);
  out.board = estimate_board_pose(out.markers, target_, camera_, options_.board);
  return out;
}

}  // namespace camstick::vision
