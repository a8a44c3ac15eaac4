#pragma once
/// ArUco marker detection (OpenCV 4.6 contrib) in a fisheye image: the corners of every
/// marker of the dictionary, in OpenCV's order (see target_model.h), in distorted pixels
/// (px; (0, 0) is the centre of the first pixel). Corners are refined to sub-pixel
/// accuracy on the image gradients (cornerSubPix); the edges of a 10 cm marker bend by
/// well under a pixel over the refinement window, so the distorted image needs no
/// rectification for this step.
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "core/geometry/types.h"
#include "core/vision/gray_image.h"

namespace camstick::vision {

struct MarkerObservation {
  int id = 0;
  std::array<Eigen::Vector2d, 4> corners_px;
};

struct DetectorOptions {
  bool subpixel = true;           ///< refine corners with cornerSubPix
  int subpixel_window_px = 4;     ///< half-size of the refinement window (px)
  double subpixel_accuracy_px = 0.005;  ///< refinement stops below this step (px)
  double min_marker_perimeter_rate = 0.02;  ///< smallest marker perimeter / image size
  /// Throws InputError "<context>: detector.<field> ..." for a value out of range.
  void validate(const std::string& context) const;
};

class MarkerDetector {
 public:
  /// `dictionary` is an OpenCV predefined name (InputError when unknown).
  MarkerDetector(const std::string& dictionary, const DetectorOptions& options = {});
  ~MarkerDetector();
  MarkerDetector(MarkerDetector&&) noexcept;
  MarkerDetector& operator=(MarkerDetector&&) noexcept;

  std::vector<MarkerObservation> detect(const GrayImage& image) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace camstick::vision
