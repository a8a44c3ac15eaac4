#include "drivers/formats/camera_intrinsics.h"

#include <fmt/format.h>

#include <cmath>

#include "core/errors.h"
#include "core/io/atomic_file.h"
#include "core/io/camera_yaml.h"
#include "core/io/text_input.h"
#include "core/io/yaml_map.h"

namespace camstick::drivers {
namespace {

/// Keys Kalibr writes beside the intrinsics that say nothing about them.
const char* const kKalibrOtherKeys[] = {"rostopic", "cam_overlaps", "T_cn_cnm1", "T_cam_imu", "timeshift_cam_imu"};
/// Keys OpenCV's calibration samples write beside the result.
const char* const kOpenCvOtherKeys[] = {"calibration_time", "calibrationDate", "nr_of_frames", "nframes",
                                        "board_width",      "board_height",    "square_size",  "flags",
                                        "fisheye_model",    "avg_reprojection_error", "per_view_reprojection_errors",
                                        "extrinsic_parameters", "image_points", "grid_points", "aspectRatio",
                                        "fix_aspect_ratio", "fix_principal_point", "zero_tangent_dist"};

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
  m.choice("dt", {"d", "f"});
  if (rows * cols != count) {
    m.fail("rows", fmt::format("{} x {}", rows, cols), fmt::format("{} values", count));
  }
  auto data = m.numbers("data", count);
  m.finish();
  return data;
}

FisheyeCamera read_opencv(io::YamlMap top, double max_incidence_deg) {
  FisheyeCamera c;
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

}  // namespace

IntrinsicsRead parse_intrinsics(const std::string& raw_text, const std::string& source_name,
                                const std::string& camera_name, double max_incidence_deg) {
  std::string text(io::strip_bom(raw_text));
  // OpenCV writes "%YAML:1.0", which YAML 1.2 parsers refuse; blanking that line keeps
  // the other lines' numbers.
  const bool opencv = text.rfind("%YAML:", 0) == 0;
  if (opencv) text.replace(0, text.find('\n'), "");
  io::YamlMap top = io::YamlMap::parse(text, source_name);
  if (opencv || top.has("camera_matrix")) return {read_opencv(top, max_incidence_deg), "opencv filestorage"};
  if (top.has(camera_name) && top.node()[camera_name].IsMap() && top.node()[camera_name]["camera_model"]) {
    IntrinsicsRead out{read_kalibr(top.map(camera_name), max_incidence_deg), "kalibr camchain " + camera_name};
    // The other cameras of a multi-camera chain are not used, but must be cameras.
    for (const auto& entry : top.node()) {
      if (entry.first.Scalar() != camera_name) top.map(entry.first.Scalar());
    }
    top.finish();
    return out;
  }
  if (top.has("fx_px")) return {io::read_camera(top), "camstick"};
  throw InputError(fmt::format("{}:1: not a camera file (expected camstick's camera YAML with fx_px, a Kalibr "
                               "camchain with {}, or OpenCV FileStorage with camera_matrix)",
                               source_name, camera_name));
}

IntrinsicsRead read_intrinsics(const std::filesystem::path& path, const std::string& camera_name,
                               double max_incidence_deg) {
  return parse_intrinsics(io::read_file(path), path.string(), camera_name, max_incidence_deg);
}

}  // namespace camstick::drivers
