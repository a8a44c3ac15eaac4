#include "drivers/formats/camera_intrinsics.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/errors.h"
#include "core/io/atomic_file.h"
#include "core/io/camera_yaml.h"
#include "core/io/text_input.h"
#include "core/io/yaml_map.h"

namespace camstick::drivers {
namespace {

/// Keys Kalibr (and OpenVINS' camchains: T_imu_cam) write beside the intrinsics that say
/// nothing about them.
const char* const kKalibrOtherKeys[] = {"rostopic",  "cam_overlaps",      "T_cn_cnm1",
                                        "T_cam_imu", "timeshift_cam_imu", "T_imu_cam"};
/// Keys OpenCV's calibration samples (and ROS's camera_calibration_parsers) write beside
/// the result.
const char* const kOpenCvOtherKeys[] = {"calibration_time", "calibrationDate", "nr_of_frames", "nframes",
                                        "board_width",      "board_height",    "square_size",  "flags",
                                        "avg_reprojection_error", "per_view_reprojection_errors",
                                        "extrinsic_parameters", "image_points", "grid_points", "aspectRatio",
                                        "fix_aspect_ratio", "fix_principal_point", "zero_tangent_dist",
                                        "camera_name", "rectification_matrix", "projection_matrix"};

FisheyeCamera read_kalibr(io::YamlMap cam, double max_incidence_deg) {
  cam.choice("camera_model", {"pinhole"});
  cam.choice("distortion_model", {"equidistant"});
  const auto k = cam.numbers("intrinsics", 4);
  const auto d = cam.numbers("distortion_coeffs", 4);
  const auto r = cam.numbers("resolution", 2, 1.0, 100000.0);
  for (const char* key : kKalibrOtherKeys) {
    if (cam.has(key)) cam.raw(key);
  }
  cam.finish();
  FisheyeCamera c;
  c.width_px = static_cast<int>(r[0]);
  c.height_px = static_cast<int>(r[1]);
  c.fx_px = k[0];
  c.fy_px = k[1];
  c.cx_px = k[2];
  c.cy_px = k[3];
  for (int i = 0; i < 4; ++i) c.distortion[static_cast<size_t>(i)] = d[static_cast<size_t>(i)];
  c.max_incidence_rad = max_incidence_deg * M_PI / 180.0;
  c.validate(cam.file());
  return c;
}

/// An !!opencv-matrix mapping {rows, cols, dt, data}: its `count` values, row-major.
std::vector<double> opencv_matrix(io::YamlMap& top, const std::string& key, int count) {
  io::YamlMap m = top.map(key);
  const long rows = m.integer("rows", 1, 16), cols = m.integer("cols", 1, 16);
  if (m.has("dt")) m.choice("dt", {"d", "f"});  // ROS's camera_calibration_parsers write none
  if (rows * cols != count) {
    m.fail("rows", fmt::format("{} x {}", rows, cols), fmt::format("{} values", count));
  }
  auto data = m.numbers("data", count);
  m.finish();
  return data;
}

/// OpenCV's pinhole model (cv::calibrateCamera: k1 k2 p1 p2 [k3 ...]) is not OpenCV's
/// fisheye model, whatever the count of coefficients: which one a file holds is in its
/// keys, `fisheye_model` (OpenCV's calibration sample) or `distortion_model` (ROS).
/// Returns how the model was decided.
std::string check_opencv_model(io::YamlMap& top) {
  if (top.has("fisheye_model")) {
    const long fisheye = top.integer("fisheye_model", 0, 1);
    if (fisheye == 0) {
      top.fail("fisheye_model", "0: OpenCV's pinhole model (distortion k1 k2 p1 p2 [k3 ...])",
               "fisheye_model: 1, OpenCV's fisheye model: camstick has only the fisheye (equidistant) model; "
               "calibrate with cv::fisheye or convert the calibration");
    }
    if (top.has("distortion_model")) top.choice("distortion_model", {"equidistant", "fisheye"});
    return "fisheye_model: 1";
  }
  if (top.has("distortion_model")) {
    const std::string model = top.string("distortion_model");
    if (model != "equidistant" && model != "fisheye") {
      top.fail("distortion_model", "'" + model + "'",
               "equidistant (OpenCV's fisheye model: camstick has no other; plumb_bob and rational_polynomial are "
               "OpenCV's pinhole model)");
    }
    return "distortion_model: " + model;
  }
  return "4 coefficients and no fisheye_model key: read as OpenCV's fisheye model";
}

FisheyeCamera read_opencv(io::YamlMap top, double max_incidence_deg, std::string& model) {
  FisheyeCamera c;
  model = check_opencv_model(top);
  c.width_px = static_cast<int>(top.integer("image_width", 1, 100000));
  c.height_px = static_cast<int>(top.integer("image_height", 1, 100000));
  const auto K = opencv_matrix(top, "camera_matrix", 9);
  const auto D = opencv_matrix(top, "distortion_coefficients", 4);
  for (const char* key : kOpenCvOtherKeys) {
    if (top.has(key)) top.raw(key);
  }
  top.finish();
  if (K[1] != 0.0 || K[3] != 0.0 || K[6] != 0.0 || K[7] != 0.0 || K[8] != 1.0) {
    top.fail("camera_matrix", "not [fx 0 cx; 0 fy cy; 0 0 1]", "a camera matrix without skew");
  }
  c.fx_px = K[0];
  c.cx_px = K[2];
  c.fy_px = K[4];
  c.cy_px = K[5];
  for (int i = 0; i < 4; ++i) c.distortion[static_cast<size_t>(i)] = D[static_cast<size_t>(i)];
  c.max_incidence_rad = max_incidence_deg * M_PI / 180.0;
  c.validate(top.file());
  return c;
}

/// A mapping that is a Kalibr camera: it has the keys every Kalibr camera has.
bool is_kalibr_camera(const YAML::Node& node) {
  return node.IsMap() && (node["camera_model"] || node["intrinsics"] || node["distortion_coeffs"]);
}

}  // namespace

IntrinsicsRead parse_intrinsics(const std::string& raw_text, const std::string& source_name,
                                const std::string& camera_name, double max_incidence_deg) {
  std::string text(io::strip_bom(raw_text));
  // OpenCV and OpenVINS write "%YAML:1.0", which YAML 1.2 parsers refuse: blanking that
  // line keeps the other lines' numbers. It says nothing about the format: OpenVINS puts
  // it above Kalibr camchains.
  if (text.rfind("%YAML:", 0) == 0) text.erase(0, std::min(text.find('\n'), text.size()));
  io::YamlMap top = io::YamlMap::parse(text, source_name);
  // The format from the keys.
  std::vector<std::string> cameras;
  for (const auto& entry : top.node()) {
    if (is_kalibr_camera(entry.second)) cameras.push_back(entry.first.Scalar());
  }
  const bool opencv = top.has("camera_matrix") || top.has("distortion_coefficients");
  const bool camstick = top.has("fx_px");
  if (static_cast<int>(opencv) + static_cast<int>(camstick) + static_cast<int>(!cameras.empty()) > 1) {
    throw InputError(fmt::format("{}:1: keys of more than one camera format ({}{}{}; expected one of camstick's "
                                 "camera YAML, a Kalibr camchain, OpenCV FileStorage)",
                                 source_name, camstick ? "fx_px " : "", opencv ? "camera_matrix " : "",
                                 cameras.empty() ? "" : "Kalibr " + cameras.front()));
  }
  if (opencv) {
    std::string model;
    FisheyeCamera camera = read_opencv(top, max_incidence_deg, model);
    return {camera, "opencv filestorage, " + model};
  }
  if (!cameras.empty()) {
    if (!top.has(camera_name) || !is_kalibr_camera(top.node()[camera_name])) {
      std::string names;
      for (const std::string& c : cameras) names += (names.empty() ? "" : ", ") + c;
      throw InputError(fmt::format("{}:1: no camera '{}' in the Kalibr camchain (it has {}; expected --camera-name "
                                   "to name one)",
                                   source_name, camera_name, names));
    }
    IntrinsicsRead out{read_kalibr(top.map(camera_name), max_incidence_deg), "kalibr camchain " + camera_name};
    // The other cameras of a multi-camera chain are not used, but must be cameras.
    for (const auto& entry : top.node()) {
      if (entry.first.Scalar() != camera_name) top.map(entry.first.Scalar());
    }
    top.finish();
    return out;
  }
  if (camstick) return {io::read_camera(top), "camstick"};
  throw InputError(fmt::format("{}:1: not a camera file (expected camstick's camera YAML with fx_px, a Kalibr "
                               "camchain with {}, or OpenCV FileStorage with camera_matrix)",
                               source_name, camera_name));
}

IntrinsicsRead read_intrinsics(const std::filesystem::path& path, const std::string& camera_name,
                               double max_incidence_deg) {
  return parse_intrinsics(io::read_file(path), path.string(), camera_name, max_incidence_deg);
}

}  // namespace camstick::drivers
