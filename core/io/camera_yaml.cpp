#include "core/io/camera_yaml.h"

#include <cmath>

namespace camstick::io {

FisheyeCamera read_camera(YamlMap camera_map) {
  FisheyeCamera camera;
  camera.width_px = static_cast<int>(camera_map.integer("width_px", 1, 100000));
  camera.height_px = static_cast<int>(camera_map.integer("height_px", 1, 100000));
  camera.fx_px = camera_map.number("fx_px");
  camera.fy_px = camera_map.number("fy_px");
  camera.cx_px = camera_map.number("cx_px");
  camera.cy_px = camera_map.number("cy_px");
  const auto d = camera_map.numbers("distortion", 4);
  for (int i = 0; i < 4; ++i) camera.distortion[i] = d[i];
  camera.max_incidence_rad = camera_map.number("max_incidence_deg", 1.0, 179.0) * M_PI / 180.0;
  camera_map.finish();
  camera.validate(camera_map.file());
  return camera;
}

void emit_camera(YAML::Emitter& out, const FisheyeCamera& camera) {
  out << YAML::BeginMap;
  out << YAML::Key << "width_px" << YAML::Value << camera.width_px;
  out << YAML::Key << "height_px" << YAML::Value << camera.height_px;
  out << YAML::Key << "fx_px" << YAML::Value << camera.fx_px;
  out << YAML::Key << "fy_px" << YAML::Value << camera.fy_px;
  out << YAML::Key << "cx_px" << YAML::Value << camera.cx_px;
  out << YAML::Key << "cy_px" << YAML::Value << camera.cy_px;
  out << YAML::Key << "distortion" << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (double k : camera.distortion) out << k;
  out << YAML::EndSeq;
  out << YAML::Key << "max_incidence_deg" << YAML::Value << camera.max_incidence_rad * 180.0 / M_PI;
  out << YAML::EndMap;
}

}  // namespace camstick::io
