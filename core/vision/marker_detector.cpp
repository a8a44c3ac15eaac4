#include "core/vision/marker_detector.h"

#include <fmt/format.h>

#include <opencv2/aruco.hpp>
#include <opencv2/imgproc.hpp>

#include "core/errors.h"
#include "core/vision/aruco_dictionary.h"

namespace camstick::vision {

void DetectorOptions::validate(const std::string& context) const {
  if (subpixel_window_px < 1 || subpixel_window_px > 20) {
    throw InputError(
        fmt::format("{}: detector.subpixel_window_px is {} (expected 1..20)", context, subpixel_window_px));
  }
  if (!(subpixel_accuracy_px > 0.0)) {
    throw InputError(
        fmt::format("{}: detector.subpixel_accuracy_px is {} (expected > 0)", context, subpixel_accuracy_px));
  }
  if (!(min_marker_perimeter_rate > 0.0 && min_marker_perimeter_rate < 4.0)) {
    throw InputError(fmt::format("{}: detector.min_marker_perimeter_rate is {} (expected in (0, 4))", context,
                                 min_marker_perimeter_rate));
  }
}

struct MarkerDetector::Impl {
  cv::Ptr<cv::aruco::Dictionary> dictionary;
  cv::Ptr<cv::aruco::DetectorParameters> parameters;
};

MarkerDetector::MarkerDetector(const std::string& dictionary, const DetectorOptions& options)
    : impl_(std::make_unique<Impl>()) {
  options.validate("marker detector");
  impl_->dictionary = cv::aruco::getPredefinedDictionary(dictionary_id(dictionary, "marker detector"));
  impl_->parameters = cv::aruco::DetectorParameters::create();
  impl_->parameters->cornerRefinementMethod =
      options.subpixel ? cv::aruco::CORNER_REFINE_SUBPIX : cv::aruco::CORNER_REFINE_NONE;
  impl_->parameters->cornerRefinementWinSize = options.subpixel_window_px;
  impl_->parameters->cornerRefinementMinAccuracy = options.subpixel_accuracy_px;
  impl_->parameters->cornerRefinementMaxIterations = 50;
  impl_->parameters->minMarkerPerimeterRate = options.min_marker_perimeter_rate;
}

MarkerDetector::~MarkerDetector() = default;
MarkerDetector::MarkerDetector(MarkerDetector&&) noexcept = default;
MarkerDetector& MarkerDetector::operator=(MarkerDetector&&) noexcept = default;

std::vector<MarkerObservation> MarkerDetector::detect(const GrayImage& image) const {
  const cv::Mat gray(image.height, image.width, CV_8UC1, const_cast<std::uint8_t*>(image.data), image.stride_bytes);
  std::vector<std::vector<cv::Point2f>> corners;
  std::vector<int> ids;
  cv::aruco::detectMarkers(gray, impl_->dictionary, corners, ids, impl_->parameters);
  std::vector<MarkerObservation> out;
  out.reserve(ids.size());
  for (size_t i = 0; i < ids.size(); ++i) {
    MarkerObservation o;
    o.id = ids[i];
    for (int k = 0; k < 4; ++k) o.corners_px[k] = Eigen::Vector2d(corners[i][k].x, corners[i][k].y);
    out.push_back(o);
  }
  return out;
}

}  // namespace camstick::vision
