#pragma once
/// Camera intrinsics from the files other calibration tools write, as camstick's
/// FisheyeCamera (OpenCV's fisheye model = Kalibr's pinhole + equidistant):
///   - camstick's camera YAML (core/io/camera_yaml.h): width_px, fx_px, ..., distortion;
///   - a Kalibr camchain (camchain.yaml, camchain-imucam.yaml, and OpenVINS'
///     kalibr_imucam_chain.yaml, which starts with "%YAML:1.0"): `cam0: {camera_model:
///     pinhole, distortion_model: equidistant, intrinsics: [fu, fv, pu, pv],
///     distortion_coeffs: [k1, k2, k3, k4], resolution: [width, height], ...}`;
///   - OpenCV FileStorage YAML (`camera_matrix` and `distortion_coefficients` as
///     `!!opencv-matrix`, `image_width`, `image_height`), as cv::fisheye::calibrate's
///     results are usually saved, and ROS's camera_calibration_parsers YAML (the same keys,
///     `distortion_model: equidistant`).
/// The format is recognised from the keys, never from a `%YAML:1.0` line (OpenCV and
/// OpenVINS both write one; it is blanked before parsing). Models camstick does not have
/// are refused by name: Kalibr's radtan, fov, omni, ds, eucm, ...; OpenCV's pinhole model
/// (`fisheye_model: 0`, `distortion_model: plumb_bob`), even with 4 coefficients. An
/// OpenCV file with neither key and 4 coefficients is read as the fisheye model, and
/// IntrinsicsRead::format says so. Every error is an InputError naming file, line and key.
#include <filesystem>
#include <string>

#include "core/camera/fisheye_camera.h"

namespace camstick::drivers {

/// What the file was ("camstick", "kalibr camchain cam0", "opencv filestorage, fisheye_model: 1", ...).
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
