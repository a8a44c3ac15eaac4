#pragma once
/// The camera intrinsics as YAML, one schema for scenarios, dataset.yaml and drivers:
/// {width_px, height_px, fx_px, fy_px, cx_px, cy_px (px), distortion: [k1, k2, k3, k4],
/// max_incidence_deg (deg)} — OpenCV's fisheye model (core/camera/fisheye_camera.h).
#include <yaml-cpp/yaml.h>

#include "core/camera/fisheye_camera.h"
#include "core/io/yaml_map.h"

namespace camstick::io {

/// Reads and validates the mapping (InputError naming the field).
FisheyeCamera read_camera(YamlMap camera_map);
/// Emits the mapping (as a value; the caller has emitted the key).
void emit_camera(YAML::Emitter& out, const FisheyeCamera& camera);

}  // namespace camstick::io
