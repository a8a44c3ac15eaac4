#pragma once
/// Off-screen images of the tank and the calibration target through the OpenCV fisheye
/// camera, geometrically exact for that model. Technique: every planar surface (tank
/// floor and walls, the target's three face plates as built) is rasterised as a fine
/// grid mesh projected per vertex through the fisheye model, which only decides which
/// fragments run; each fragment then unprojects its own pixel exactly
/// (theta_d = |((u - cx) / fx, (v - cy) / fy)|, Newton on theta_d(theta) when distorted)
/// and intersects that ray with the surface's plane, so a point p_W appears where
/// FisheyeCamera::project(T_C_W p_W) says, to float precision. A plate's fragment
/// discards itself outside the plate, so its outline is exact too; the tank's outlines
/// are the meshes' (off by the chord of a 5 cm cell). Depth is the distance interpolated
/// between mesh vertices; the target stands inside the tank and is drawn over it.
/// Plates are box-filtered over k x k sub-pixel samples (options.supersampling).
/// Shading: Lambertian surfaces, homogeneous sun from above (decaying with depth by
/// K_d), co-moving spot lights (1/d^2, cos^m beam), water attenuation exp(-c d) of every
/// light path and single-scattering backscatter along the pixel's ray (sun: closed form;
/// lights: a table over pixel and distance, light_scatter_table.h) — the simplified
/// Jaffe–McGlamery model without forward scattering (sensor blur stands in for it).
/// Not modelled: refraction at the water surface (the paper's dome port removes it at the
/// camera; a camera above the water sees through the surface unbent), shadows,
/// inter-reflections.
#include <cstdint>
#include <memory>
#include <vector>

#include "core/camera/fisheye_camera.h"
#include "core/geometry/types.h"
#include "core/vision/target_model.h"
#include "render/render_options.h"

namespace camstick::render {

/// What is drawn: the target as printed (markers must name their face) in the world,
/// and the render options.
struct RenderScene {
  vision::TargetModel target;
  Pose T_W_B = Pose::Identity();  ///< target in the world (m)
  RenderOptions options;
};

/// A rendered image, valid until the next render call of the renderer that made it.
struct ImageView {
  int width = 0, height = 0;
  const std::uint8_t* bgra = nullptr;  ///< width * height * 4 bytes, row 0 = image top
};

/// Per-pixel geometry of the centre ray, for tests of the projection: the hit's plate
/// coordinates (x_F, y_F) (m) on target face `face_code` (0 xy, 1 yz, 2 zx of the
/// target's face list), or face_code < 0 for the tank (-2 floor, -3 wall), -1 for
/// nothing, and the distance along the ray (m).
struct GeometryImage {
  int width = 0, height = 0;
  std::vector<float> values;  ///< 4 per pixel: x_F, y_F, face_code, distance
};

class FisheyeRenderer {
 public:
  /// Validates the camera and scene (InputError naming the field) and compiles the
  /// shaders; the OpenGL context belongs to the calling thread.
  FisheyeRenderer(const FisheyeCamera& camera, const RenderScene& scene);
  ~FisheyeRenderer();
  FisheyeRenderer(const FisheyeRenderer&) = delete;
  FisheyeRenderer& operator=(const FisheyeRenderer&) = delete;

  /// The view from camera pose T_W_C; `frame_seed` selects the sensor noise pattern.
  ImageView render(const Pose& T_W_C, std::uint32_t frame_seed = 0);
  /// The centre-ray geometry of every pixel from T_W_C. With `interpolated`, the plate
  /// coordinates are those the rasteriser interpolates linearly between the projected
  /// mesh vertices (the plain per-vertex technique), for comparison with the exact ones.
  GeometryImage render_geometry(const Pose& T_W_C, bool interpolated = false);

  /// Changes the sensor's exposure (options.sensor.exposure) for the next frames.
  void set_exposure(double exposure);

  const FisheyeCamera& camera() const;
  /// Pose of face plate `face` (as built) in B.
  Pose T_B_F(vision::Face face) const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace camstick::render
