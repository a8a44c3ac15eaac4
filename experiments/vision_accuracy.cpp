// V1's run step: renders the views and measures the vision pipeline's error against the
// truth in each cell (experiments/vision_accuracy.h).
#include "experiments/vision_accuracy.h"

#include <fmt/format.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

#include "core/eval/statistics.h"
#include "core/geometry/look_at.h"
#include "core/geometry/pose_ops.h"
#include "core/io/atomic_file.h"
#include "core/units.h"
#include "core/vision/target_detector.h"
#include "experiments/vision_common.h"
#include "render/scenario_scene.h"
#include "sim/random_streams.h"

namespace camstick::experiments {
namespace {

// The point the views aim at, in B (m): the middle of the corner, as the hand-eye motion.
const Eigen::Vector3d kAim_B(0.06, 0.06, 0.06);
constexpr double kProbeDistanceM = 0.6;          ///< exposure probe and example images, on the diagonal
constexpr double kTurbidityViewAngleDeg = 10.0;  ///< off the diagonal, part (b)
constexpr double kExposureTopFraction = 0.005;   ///< the brightest pixels the exposure sets ...
constexpr double kExposureTargetLevel = 0.8;     ///< ... to this share of full scale
constexpr int kExampleWidthPx = 640;

/// Camera poses at `distance_m` from the aim point, `angle_rad` off the corner's diagonal,
/// at `count` directions around it; only those inside the tank, under the water and in
/// front of all three faces (5 cm margin).
std::vector<Pose> views(const sim::Scenario& s, const render::RenderScene& scene, double distance_m, double angle_rad,
                        int count, std::mt19937_64& rng) {
  const Eigen::Vector3d u = Eigen::Vector3d::Ones().normalized();
  const Eigen::Vector3d e1 = u.cross(Eigen::Vector3d::UnitZ()).normalized();
  const Eigen::Vector3d e2 = u.cross(e1);
  const double hx = 0.5 * scene.options.tank.size_m.x(), hy = 0.5 * scene.options.tank.size_m.y();
  std::vector<Pose> out;
  for (int k = 0; k < count; ++k) {
    const double phi = 2.0 * M_PI * (k + 0.5) / count;
    const Eigen::Vector3d d = std::cos(angle_rad) * u + std::sin(angle_rad) * (std::cos(phi) * e1 + std::sin(phi) * e2);
    const Eigen::Vector3d p_B = kAim_B + distance_m * d;
    const Eigen::Vector3d p_W = s.T_W_B * p_B;
    const double roll = 2.0 * M_PI * (sim::uniform01(rng) - 0.5);
    if (p_B.minCoeff() < 0.05 || std::abs(p_W.x()) > hx - 0.05 || std::abs(p_W.y()) > hy - 0.05 || p_W.z() < 0.05 ||
        p_W.z() > scene.options.tank.water_level_m - 0.05) {
      continue;
    }
    out.push_back(look_at(p_W, s.T_W_B * kAim_B, roll));
  }
  return out;
}

}  // namespace

// Sets the exposure so that the brightest kExposureTopFraction of the probe view's pixels
// sit at kExposureTargetLevel of full scale, as a camera whose only free parameter is its exposure time would (the
// paper fixes every camera parameter but that one). Returns the exposure.
double auto_exposure(render::FisheyeRenderer& renderer, const Pose& probe_T_W_C) {
  renderer.set_exposure(1.0);
  const render::ImageView view = renderer.render(probe_T_W_C, 0);
  std::vector<int> histogram(256, 0);
  const size_t pixels = static_cast<size_t>(view.width) * view.height;
  for (size_t i = 0; i < pixels; ++i) {
    const std::uint8_t* p = view.bgra + 4 * i;
    ++histogram[std::max({p[0], p[1], p[2]})];
  }
  size_t above = 0;
  int level = 255;
  const auto top = static_cast<size_t>(kExposureTopFraction * static_cast<double>(pixels));
  while (level > 1 && (above += static_cast<size_t>(histogram[level])) < top) --level;
  const double exposure = std::clamp(kExposureTargetLevel * 255.0 / level, 0.05, 50.0);
  renderer.set_exposure(exposure);
  return exposure;
}

namespace {

struct Cell {
  long views = 0, detected = 0;
  std::vector<double> m, rad, px;
  std::map<std::string, long> skipped;
};

void measure(render::FisheyeRenderer& renderer, const vision::TargetDetector& detector, const sim::Scenario& s,
             const std::vector<Pose>& poses, std::uint32_t seed, Cell& cell) {
  cv::Mat gray;
  for (size_t i = 0; i < poses.size(); ++i) {
    const render::ImageView view = renderer.render(poses[i], seed + static_cast<std::uint32_t>(i));
    const cv::Mat bgra(view.height, view.width, CV_8UC4, const_cast<std::uint8_t*>(view.bgra));
    cv::cvtColor(bgra, gray, cv::COLOR_BGRA2GRAY);
    const vision::FrameDetection f = detector.detect({gray.cols, gray.rows, gray.data, gray.step});
    ++cell.views;
    if (!f.board.pose) {
      ++cell.skipped[f.board.rejection];
      continue;
    }
    const Pose T_C_B = poses[i].inverse() * s.T_W_B;
    const PoseError e = pose_error(T_C_B, f.board.pose->T_C_B);
    cell.m.push_back(e.translation_m);
    cell.rad.push_back(e.rotation_rad);
    cell.px.push_back(vision::corner_rms_px(used_markers(f), detector.target(), detector.camera(), T_C_B));
    ++cell.detected;
  }
}

/// The table cell of `c`'s views: counts and the statistics of the views with a pose.
VisionCell cell_of(const Cell& c) {
  const Statistics m = compute_statistics(c.m), rad = compute_statistics(c.rad), px = compute_statistics(c.px);
  VisionCell cell;
  cell.views = c.views;
  cell.detected = c.detected;
  cell.skipped = c.skipped;
  cell.translation_mean_mm = m.mean * units::kMmPerM;
  cell.translation_max_mm = m.max * units::kMmPerM;
  cell.rotation_mean_deg = rad.mean * units::kDegPerRad;
  cell.rotation_max_deg = rad.max * units::kDegPerRad;
  cell.corner_rms_mean_px = px.mean;
  return cell;
}

/// A small sRGB copy of a view for the report (640 px wide).
std::string example_image(const std::filesystem::path& out_dir, const std::string& name, const sim::Scenario& s,
                          render::RenderScene scene, const Pose& T_W_C) {
  scene.options.sensor.encoding = "srgb";
  scene.options.sensor.noise_sigma = 0.0;  // noise-free: small files, and nothing to see in it at 640 px
  render::FisheyeRenderer renderer(s.camera, scene);
  auto_exposure(renderer, T_W_C);
  const render::ImageView view = renderer.render(T_W_C, 1);
  const cv::Mat bgra(view.height, view.width, CV_8UC4, const_cast<std::uint8_t*>(view.bgra));
  cv::Mat small, bgr;
  cv::resize(bgra, small, cv::Size(kExampleWidthPx, kExampleWidthPx * view.height / view.width), 0, 0, cv::INTER_AREA);
  cv::cvtColor(small, bgr, cv::COLOR_BGRA2BGR);
  std::vector<unsigned char> png;
  cv::imencode(".png", bgr, png, {cv::IMWRITE_PNG_COMPRESSION, 9});
  const std::string file = "images/" + name + ".png";
  io::write_file_atomically(out_dir / file, std::string(png.begin(), png.end()));
  return file;
}

}  // namespace

VisionAccuracyResult run_vision_accuracy(const ReproduceOptions& options, const VisionAccuracyConfig& config) {
  const sim::Scenario clear = load_scenario_for(options, "vision_accuracy.yaml");
  const sim::Scenario turbid = load_scenario_for(options, "vision_turbid.yaml");
  const sim::Scenario air = load_scenario_for(options, "paper_handeye_rendered.yaml");
  VisionAccuracyResult result;
  result.clear = scenario_facts(clear);
  result.turbid_name = turbid.name;
  result.scenario_files = {clear.file, turbid.file, air.file};
  result.probe_distance_m = kProbeDistanceM;
  result.turbidity_view_angle_deg = kTurbidityViewAngleDeg;
  result.exposure_top_fraction = kExposureTopFraction;
  result.exposure_target_level = kExposureTargetLevel;
  result.example_width_px = kExampleWidthPx;
  auto rng = sim::make_stream(clear.seed, "v1.views", 0);
  int id = 0;

  // (a) Distance and viewing angle, clear water.
  const render::RenderScene clear_scene = render::make_render_scene(clear);
  render::FisheyeRenderer clear_renderer(clear.camera, clear_scene);
  const Pose probe = look_at(clear.T_W_B * (kAim_B + kProbeDistanceM * Eigen::Vector3d::Ones().normalized()),
                             clear.T_W_B * kAim_B, 0.0);
  const double clear_exposure = auto_exposure(clear_renderer, probe);
  const vision::TargetDetector clear_detector(clear_scene.target, clear.camera, detector_options_for(clear_scene));
  result.clear_exposure = clear_exposure;
  result.min_markers = clear_detector.options().board.min_markers;
  for (const double distance : config.distances_m) {
    for (const double angle : config.view_angles_deg) {
      progress(options, "V1", fmt::format("clear water, {:g} m, {:g} deg off the diagonal", distance, angle));
      Cell cell;
      measure(clear_renderer, clear_detector, clear,
              views(clear, clear_scene, distance, angle / units::kDegPerRad, config.views_per_cell, rng),
              static_cast<std::uint32_t>(id * 1000), cell);
      VisionCell row = cell_of(cell);
      row.id = ++id;
      row.part = "distance_angle";
      row.water = clear_scene.options.water.preset;
      row.distance_m = distance;
      row.view_angle_deg = angle;
      row.exposure = clear_exposure;
      result.cells.push_back(row);
    }
  }

  // (b) Turbidity: the dyed water's scattering scaled, the dye's absorption kept.
  const render::RenderScene turbid_base = render::make_render_scene(turbid);
  const Eigen::Vector3d absorption =
      turbid_base.options.water.attenuation_per_m - turbid_base.options.water.scattering_per_m;
  for (const double scale : config.scattering_scales) {
    render::RenderScene scene = turbid_base;
    scene.options.water.scattering_per_m = scale * turbid_base.options.water.scattering_per_m;
    scene.options.water.attenuation_per_m = absorption + scene.options.water.scattering_per_m;
    render::FisheyeRenderer renderer(turbid.camera, scene);
    const double exposure = auto_exposure(renderer, probe);
    const vision::TargetDetector detector(scene.target, turbid.camera, detector_options_for(scene));
    for (const double distance : config.turbidity_distances_m) {
      progress(options, "V1", fmt::format("dyed water, scattering x{:g}, {:g} m", scale, distance));
      Cell cell;
      measure(renderer, detector, turbid,
              views(turbid, scene, distance, kTurbidityViewAngleDeg * units::kRadPerDeg, config.turbidity_views, rng),
              static_cast<std::uint32_t>(id * 1000), cell);
      VisionCell row = cell_of(cell);
      row.id = ++id;
      row.part = "turbidity";
      row.water = "dyed_scattering";
      row.scattering_scale = scale;
      row.scattering_green_per_m = scene.options.water.scattering_per_m.y();
      row.attenuation_green_per_m = scene.options.water.attenuation_per_m.y();
      row.distance_m = distance;
      row.exposure = exposure;
      result.cells.push_back(row);
    }
  }
  if (config.write_images) {
    const Pose T_W_C = look_at(clear.T_W_B * (kAim_B + kProbeDistanceM * Eigen::Vector3d::Ones().normalized()),
                               clear.T_W_B * kAim_B, 0.0);
    render::RenderScene air_scene = render::make_render_scene(air);
    render::RenderScene sun_only = turbid_base, lights_only = turbid_base;
    sun_only.options.lights.clear();
    lights_only.options.sun.enabled = false;
    const std::pair<std::string, std::pair<const sim::Scenario*, render::RenderScene>> examples[] = {
        {"v1_in_air", {&air, air_scene}},
        {"v1_clear_water", {&clear, clear_scene}},
        {"v1_turbid_sun", {&turbid, sun_only}},
        {"v1_turbid_colocated_lights", {&turbid, lights_only}},
        {"v1_turbid_mixed", {&turbid, turbid_base}}};
    for (const auto& [name, example] : examples) {
      result.figures.push_back(example_image(options.out_dir, name, *example.first, example.second, T_W_C));
    }
  }
  return result;
}

namespace {
VisionAccuracyResult run_vision_accuracy_default(const ReproduceOptions& options) {
  VisionAccuracyConfig config;
  if (options.max_duration_s > 0.0 || options.max_datasets > 0) {
    // A quick look (reproduce's shortening options): a corner of each table.
    config.distances_m = {0.5, 1.2};
    config.view_angles_deg = {0.0, 30.0};
    config.views_per_cell = 2;
    config.scattering_scales = {0.0, 1.0, 4.0};
    config.turbidity_views = 2;
  }
  return run_vision_accuracy(options, config);
}
}  // namespace

CAMSTICK_REGISTER_RUN_AND_REPORT("V1", "Vision pipeline error over distance, viewing angle and turbidity",
                                 run_vision_accuracy_default, report_vision_accuracy);

}  // namespace camstick::experiments
