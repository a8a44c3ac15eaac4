#pragma once
/// Camera intrinsics from the files other calibration tools write, as camstick's
/// FisheyeCamera (OpenCV's fisheye model = Kalibr's pinhole + equidistant):
///   - camstick's camera YAML (core/io/camera_yaml.h): width_px, fx_px, ..., distortion;
///   - a Kalibr camchain (camchain.yaml): `cam0: {camera_model: pinhole,
///     distortion_model: equidistant, intrinsics: [fu, fv, pu, pv], distortion_coeffs:
///     [k1, k2, k3, k4], resolution: [width, height], ...}`;
///   - OpenCV FileStorage YAML (`%YAML:1.0`, `camera_matrix` and
///     `distortion_coefficients` as `!!opencv-matrix`, `image_width`, `image_height`), as
///     cv::fisheye::calibrate's results are usually saved.
/// The format is recognised from the content. Every error is an InputError naming file,
/// line and key; other camera or distortion models are refused by name.
#include <filesystem>
#include <string>

#include "core/camera/fisheye_camera.h"

namespace camstick::drivers {

/// What the file was ("camstick", "kalibr camchain cam0", "opencv filestorage").
struct IntrinsicsRead {
  FisheyeCamera camera;
  std::string format;
};

/// Reads intrinsics; `camera_name` picks the camera of a Kalibr camchain (default cam0).
/// max_incidence_deg, which neither Kalibr nor OpenCV store, is `max_incidence_deg`.
IntrinsicsRead read_intrinsics(const std::filesystem::path& path, const std::string& camera_name = "cam0",
                               double max_incidence_deg = 90.0);
/// The same from text (`source_name` names it in errors).
IntrinsicsRead parse_intrinsics(const std::string& text, const std::string& source_name,
                                const std::string& camera_name = "cam0", double max_incidence_deg = 90.0);

}  // namespace camstick::drivers
