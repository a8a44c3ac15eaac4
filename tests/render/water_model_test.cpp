// The renderer's water and light model against the closed forms it implements: a
// co-moving light on the optical axis seen on a wall straight ahead (1/d^2 and exp(-c d)
// on both legs), the sun's diffuse light on a vertical wall (K_d with depth, the
// (1 + n_z) / 2 sky factor) and the sun's backscatter along a horizontal ray, and the
// lights' backscatter against an independent quadrature of its integral.
#include <gtest/gtest.h>

#include "render/fisheye_renderer.h"
#include "render/light_scatter_table.h"
#include "tests/render/view_poses.h"

namespace camstick {
namespace {

// A small camera: the model is per pixel, the image size does not matter here.
FisheyeCamera small_camera() {
  FisheyeCamera c;
  c.width_px = 160;
  c.height_px = 120;
  c.fx_px = c.fy_px = 65.56;
  c.cx_px = 79.5;
  c.cy_px = 59.5;
  return c;
}

vision::TargetModel target() {
  vision::TargetModel t;
  t.markers.push_back({0, vision::Face::xy, vision::face_marker_pose(vision::Face::xy, 0.075, 0.075)});
  return t;
}

/// Linear value (0..1) of each channel at the image centre, averaged over the 2 x 2
/// centre pixels.
Eigen::Vector3d centre_value(const render::ImageView& v) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (int dv = 0; dv < 2; ++dv) {
    for (int du = 0; du < 2; ++du) {
      const std::uint8_t* p = v.bgra + 4 * ((v.height / 2 - 1 + dv) * v.width + v.width / 2 - 1 + du);
      sum += Eigen::Vector3d(p[2], p[1], p[0]) / 255.0;
    }
  }
  return sum / 4.0;
}

// Albedo of the tank walls (render/fisheye_renderer.cpp).
const Eigen::Vector3d kWall(0.45, 0.50, 0.55);

// 8-bit rounding is +-0.5/255 per pixel; the centre pixels straddle the axis by half a
// pixel (1.1 mrad), which changes 1/d^2 and the path by < 1e-5 relative. One step.
constexpr double kQuantisation = 1.0 / 255.0;

TEST(WaterModel, CoMovingLightOnAWallFollowsInverseSquareAndAttenuation) {
  render::RenderScene scene;
  scene.target = target();
  scene.T_W_B.translation() = Eigen::Vector3d(-1.1, -0.5, 0.0);
  scene.options.water = render::water_preset("clear", "test");
  scene.options.water.scattering_per_m.setZero();  // no backscatter: the direct light alone
  scene.options.water.attenuation_per_m = Eigen::Vector3d(0.8, 0.3, 0.5);
  scene.options.sun.enabled = false;
  render::LightOptions light;  // at the camera, along its axis
  light.intensity = Eigen::Vector3d(0.3, 0.4, 0.5);
  scene.options.lights.push_back(light);
  scene.options.sensor.exposure = 1.0;
  render::FisheyeRenderer renderer(small_camera(), scene);
  for (const double d : {0.4, 0.7}) {
    const Eigen::Vector3d eye(1.1 - d, 0.1, 0.4);
    const Pose T_W_C = test::look_at(eye, Eigen::Vector3d(1.1, 0.1, 0.4));
    const Eigen::Vector3d value = centre_value(renderer.render(T_W_C));
    for (int ch = 0; ch < 3; ++ch) {
      const double c = scene.options.water.attenuation_per_m[ch];
      const double expected = kWall[ch] / M_PI * light.intensity[ch] / (d * d) * std::exp(-2.0 * c * d);
      EXPECT_NEAR(value[ch], expected, kQuantisation) << "channel " << ch << " at " << d << " m";
    }
  }
}

TEST(WaterModel, SunOnAVerticalWallWithItsBackscatterMatchesTheClosedForm) {
  render::RenderScene scene;
  scene.target = target();
  scene.T_W_B.translation() = Eigen::Vector3d(-1.1, -0.5, 0.0);
  scene.options.water = render::water_preset("dyed_scattering", "test");
  scene.options.sun.irradiance = Eigen::Vector3d(3.0, 3.0, 3.0);
  render::FisheyeRenderer renderer(small_camera(), scene);
  const double z = 0.3, d = 0.6;  // a horizontal ray at 0.3 m height to the wall 0.6 m ahead
  const Pose T_W_C = test::look_at(Eigen::Vector3d(1.1 - d, 0.1, z), Eigen::Vector3d(1.1, 0.1, z));
  const Eigen::Vector3d value = centre_value(renderer.render(T_W_C));
  const auto& w = scene.options.water;
  for (int ch = 0; ch < 3; ++ch) {
    const double c = w.attenuation_per_m[ch], b = w.scattering_per_m[ch], kd = w.downwelling_per_m[ch];
    const double E = 3.0 * std::exp(-kd * (0.8 - z));  // K_d over the depth below the surface
    const double direct = kWall[ch] / M_PI * E * 0.5 * std::exp(-c * d);  // n_z = 0: half the sky
    const double backscatter = b / (2.0 * M_PI) * E * (1.0 - std::exp(-c * d)) / c;
    EXPECT_NEAR(value[ch], direct + backscatter, kQuantisation) << "channel " << ch;
  }
}

TEST(WaterModel, LightBackscatterTableMatchesAnIndependentQuadrature) {
  const FisheyeCamera camera = small_camera();
  render::WaterOptions water = render::water_preset("dyed_scattering", "test");
  render::LightOptions light;
  light.T_C_L.translation() = Eigen::Vector3d(0.12, 0.0, 0.0);
  light.T_C_L.linear() = Eigen::AngleAxisd(-0.17, Eigen::Vector3d::UnitY()).toRotationMatrix();
  const double range = 2.5;
  const render::LightScatterTable table = render::make_light_scatter_table(camera, {light}, water, range, 8, 6, 16);
  // Texel (i, j, k): pixel ((i + 1/2) / nu * W - 1/2, ...), distance range ((k + 1/2) / ns)^2.
  const int i = 5, j = 2, k = 11;
  const Eigen::Vector2d uv((i + 0.5) / 8 * camera.width_px - 0.5, (j + 0.5) / 6 * camera.height_px - 0.5);
  const Eigen::Vector3d r = camera.unproject(uv);
  const double s = range * std::pow((k + 0.5) / 16, 2);
  // Midpoint rule with 20000 steps: relative error below 1e-6 for this smooth integrand.
  Eigen::Vector3d expected = Eigen::Vector3d::Zero();
  const int steps = 20000;
  const double m = std::log(0.5) / std::log(std::cos(light.beam_half_angle_deg * M_PI / 180.0));
  for (int n = 0; n < steps; ++n) {
    const double sigma = (n + 0.5) * s / steps;
    const Eigen::Vector3d d = sigma * r - light.T_C_L.translation();
    const double dist = std::max(d.norm(), 0.01);
    const double cos_axis = (d / dist).dot(light.T_C_L.linear().col(2));
    if (cos_axis <= 0) continue;
    const double g = water.phase_g, cos_angle = (d / dist).dot(-r);
    const double phase = (1 - g * g) / (4 * M_PI * std::pow(1 + g * g - 2 * g * cos_angle, 1.5));
    for (int ch = 0; ch < 3; ++ch) {
      expected[ch] += water.scattering_per_m[ch] * light.intensity[ch] * phase * std::pow(cos_axis, m) / (dist * dist) *
                      std::exp(-water.attenuation_per_m[ch] * (dist + sigma)) * s / steps;
    }
  }
  const float* texel = &table.rgba[((static_cast<size_t>(k) * 6 + j) * 8 + i) * 4];
  for (int ch = 0; ch < 3; ++ch) {
    // The table integrates with 4 midpoint steps per distance bin (bins of ~0.1 m here
    // on a light 0.12 m off the ray): 1 % relative.
    EXPECT_NEAR(texel[ch], expected[ch], 0.01 * expected[ch]) << "channel " << ch;
  }
  EXPECT_GT(expected.minCoeff(), 0.0);
}

}  // namespace
}  // namespace camstick
