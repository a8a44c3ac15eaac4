// V1: the vision pipeline's own error against the truth (experiments/vision_accuracy.h).
#include "experiments/vision_accuracy.h"

#include <fmt/format.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

#include "core/units.h"
#include "core/eval/statistics.h"
#include "core/geometry/look_at.h"
#include "core/geometry/pose_ops.h"
#include "core/io/atomic_file.h"
#include "core/version.h"
#include "core/vision/target_detector.h"
#include "experiments/common.h"
#include "experiments/paper_values.h"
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

nlohmann::json cell_json(const Cell& c) {
  const Statistics m = compute_statistics(c.m), rad = compute_statistics(c.rad), px = compute_statistics(c.px);
  return {{"views", c.views},
          {"detected", c.detected},
          {"detection_rate", c.views > 0 ? static_cast<double>(c.detected) / c.views : 0.0},
          {"skipped", c.skipped},
          {"translation_mean_mm", m.mean * units::kMmPerM},
          {"translation_max_mm", m.max * units::kMmPerM},
          {"rotation_mean_deg", rad.mean * units::kDegPerRad},
          {"rotation_max_deg", rad.max * units::kDegPerRad},
          {"corner_rms_mean_px", px.mean},
          {"with_pose_percent", c.views > 0 ? 100.0 * static_cast<double>(c.detected) / c.views : 0.0},
          {"rejected", c.views - c.detected}};
}

/// "none" or "reason n; ..." for the views without a pose.
std::string rejections(const Cell& c) {
  std::string text;
  for (const auto& [reason, n] : c.skipped) text += fmt::format("{}{} {}", text.empty() ? "" : "; ", reason, n);
  return text.empty() ? "none" : text;
}

std::string cell_cells(const Cell& c) {
  if (c.views == 0) return "| 0 | - | - | - | - | - |";
  const Statistics m = compute_statistics(c.m), rad = compute_statistics(c.rad), px = compute_statistics(c.px);
  if (c.detected == 0) return fmt::format("| {} | 0 % | {} | - | - | - |", c.views, rejections(c));
  return fmt::format("| {} | {:.0f} % | {} | {} / {} | {} / {} | {} |", c.views, 100.0 * c.detected / c.views, rejections(c),
                     fixed(m.mean * units::kMmPerM, 3), fixed(m.max * units::kMmPerM, 3), fixed(rad.mean * units::kDegPerRad, 4),
                     fixed(rad.max * units::kDegPerRad, 4), fixed(px.mean, 3));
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


/// "grows" when the values increase at every step, "falls" when they decrease at every
/// step, "does not grow monotonically" otherwise; the steps as "a -> b -> c".
std::string trend(const std::vector<double>& values, int decimals) {
  bool up = values.size() > 1, down = values.size() > 1;
  std::string steps;
  for (size_t i = 0; i < values.size(); ++i) {
    if (i > 0) {
      up = up && values[i] > values[i - 1];
      down = down && values[i] < values[i - 1];
    }
    steps += (i ? " -> " : "") + fixed(values[i], decimals);
  }
  return fmt::format("{} ({})", up ? "grows" : down ? "falls" : "does not grow monotonically", steps);
}

/// The trend sentences of V1, computed from its rows: along distance at each angle, along
/// the angle at each distance, along the scattering at each distance; and where the
/// views without a pose are.
std::string reading_the_tables(const nlohmann::json& rows, nlohmann::json& cited) {
  std::map<double, std::map<double, const nlohmann::json*>> by_angle, by_distance, by_scale;
  for (const auto& row : rows) {
    if (row["detected"].get<long>() == 0) continue;
    if (row["part"] == "distance_angle") {
      by_angle[row["view_angle_deg"].get<double>()][row["distance_m"].get<double>()] = &row;
      by_distance[row["distance_m"].get<double>()][row["view_angle_deg"].get<double>()] = &row;
    } else {
      by_scale[row["distance_m"].get<double>()][row["scattering_scale"].get<double>()] = &row;
    }
  }
  const auto series = [](const std::map<double, const nlohmann::json*>& cells, const char* key) {
    std::vector<double> v;
    for (const auto& [x, row] : cells) v.push_back((*row)[key].get<double>());
    return v;
  };
  const auto axis = [](const std::map<double, const nlohmann::json*>& cells, const char* unit) {
    std::vector<std::string> v;
    for (const auto& [x, row] : cells) v.push_back(fmt::format("{:g}{}", x, unit));
    return fmt::format("{}", fmt::join(v, ", "));
  };
  std::string md = "**Reading the tables** (computed from them; mean errors over the views with a pose).";
  md += " In clear water, over distance:";
  for (const auto& [angle, cells] : by_angle) {
    if (cells.size() < 2) continue;
    md += fmt::format(" at {:g} deg ({}) the translation error {} and the rotation error {};", angle,
                      axis(cells, " m"), trend(series(cells, "translation_mean_mm"), 3),
                      trend(series(cells, "rotation_mean_deg"), 4));
  }
  md += " over the viewing angle:";
  for (const auto& [distance, cells] : by_distance) {
    if (cells.size() < 2) continue;
    md += fmt::format(" at {:g} m ({}) the translation error {} and the rotation error {};", distance,
                      axis(cells, " deg"), trend(series(cells, "translation_mean_mm"), 3),
                      trend(series(cells, "rotation_mean_deg"), 4));
  }
  md += " with turbidity:";
  for (const auto& [distance, cells] : by_scale) {
    if (cells.size() < 2) continue;
    md += fmt::format(" at {:g} m (b scale {}) the translation error {};", distance, axis(cells, ""),
                      trend(series(cells, "translation_mean_mm"), 3));
  }
  if (md.back() == ';') md.back() = '.';
  // Where detection or the pose gates fail: the first scattering scale with views without a
  // pose, per distance, and the clear-water cells that lost views.
  long rejected_clear = 0, rejected_turbid = 0;
  std::map<double, double> first_loss;
  for (const auto& row : rows) {
    const long rejected = row["rejected"].get<long>();
    if (row["part"] == "distance_angle") {
      rejected_clear += rejected;
    } else {
      rejected_turbid += rejected;
      const double d = row["distance_m"].get<double>();
      if (rejected > 0 && !first_loss.count(d)) first_loss[d] = row["scattering_scale"].get<double>();
    }
  }
  cited["views_without_pose_clear"] = rejected_clear;
  cited["views_without_pose_turbid"] = rejected_turbid;
  md += fmt::format(" Views without a pose (each counted by its reason in the tables): {} in clear water, {} in the "
                    "dyed water", rejected_clear, rejected_turbid);
  for (const auto& [d, scale] : first_loss) md += fmt::format("; at {:g} m the first from b scale {:g} on", d, scale);
  md += ".";
  // The worst accepted pose: what the pose gates let through.
  const nlohmann::json* worst = nullptr;
  for (const auto& row : rows) {
    if (row["detected"].get<long>() > 0 &&
        (!worst || row["translation_max_mm"].get<double>() > (*worst)["translation_max_mm"].get<double>())) {
      worst = &row;
    }
  }
  if (worst) {
    md += fmt::format(" The largest error of an accepted pose is {} mm / {} deg ({} water, {:g} m{}).",
                      fixed((*worst)["translation_max_mm"].get<double>(), 3),
                      fixed((*worst)["rotation_max_deg"].get<double>(), 4), (*worst)["water"].get<std::string>(),
                      (*worst)["distance_m"].get<double>(),
                      worst->contains("view_angle_deg")
                          ? fmt::format(", {:g} deg", (*worst)["view_angle_deg"].get<double>())
                          : fmt::format(", b scale {:g}", (*worst)["scattering_scale"].get<double>()));
  }
  return md + "\n\n";
}

}  // namespace

ExperimentResult run_vision_accuracy(const ReproduceOptions& options, const VisionAccuracyConfig& config) {
  const sim::Scenario clear = load_scenario_for(options, "vision_accuracy.yaml");
  const sim::Scenario turbid = load_scenario_for(options, "vision_turbid.yaml");
  const sim::Scenario air = load_scenario_for(options, "paper_handeye_rendered.yaml");
  ExperimentResult result;
  result.scenarios = {clear.file, turbid.file, air.file};
  auto rng = sim::make_stream(clear.seed, "v1.views", 0);
  nlohmann::json rows = nlohmann::json::array();
  int id = 0;

  // (a) Distance and viewing angle, clear water.
  const render::RenderScene clear_scene = render::make_render_scene(clear);
  render::FisheyeRenderer clear_renderer(clear.camera, clear_scene);
  const Pose probe = look_at(clear.T_W_B * (kAim_B + kProbeDistanceM * Eigen::Vector3d::Ones().normalized()),
                             clear.T_W_B * kAim_B, 0.0);
  const double clear_exposure = auto_exposure(clear_renderer, probe);
  const vision::TargetDetector clear_detector(clear_scene.target, clear.camera, detector_options_for(clear_scene));
  std::string table_a;
  for (const double distance : config.distances_m) {
    for (const double angle : config.view_angles_deg) {
      progress(options, "V1", fmt::format("clear water, {:g} m, {:g} deg off the diagonal", distance, angle));
      Cell cell;
      measure(clear_renderer, clear_detector, clear, views(clear, clear_scene, distance, angle / units::kDegPerRad,
                                                           config.views_per_cell, rng),
              static_cast<std::uint32_t>(id * 1000), cell);
      nlohmann::json row = cell_json(cell);
      row["id"] = ++id;
      row["part"] = "distance_angle";
      row["water"] = clear_scene.options.water.preset;
      row["distance_m"] = distance;
      row["view_angle_deg"] = angle;
      row["exposure"] = clear_exposure;
      rows.push_back(row);
      table_a += fmt::format("| {:g} | {:g} {}\n", distance, angle, cell_cells(cell));
    }
  }

  // (b) Turbidity: the dyed water's scattering scaled, the dye's absorption kept.
  const render::RenderScene turbid_base = render::make_render_scene(turbid);
  const Eigen::Vector3d absorption =
      turbid_base.options.water.attenuation_per_m - turbid_base.options.water.scattering_per_m;
  std::string table_b;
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
      measure(renderer, detector, turbid, views(turbid, scene, distance, kTurbidityViewAngleDeg * units::kRadPerDeg, config.turbidity_views, rng),
              static_cast<std::uint32_t>(id * 1000), cell);
      nlohmann::json row = cell_json(cell);
      row["id"] = ++id;
      row["part"] = "turbidity";
      row["water"] = "dyed_scattering";
      row["scattering_scale"] = scale;
      row["scattering_green_per_m"] = scene.options.water.scattering_per_m.y();
      row["attenuation_green_per_m"] = scene.options.water.attenuation_per_m.y();
      row["distance_m"] = distance;
      row["exposure"] = exposure;
      rows.push_back(row);
      table_b += fmt::format("| {:g} | {} / {} | {} | {:g} {}\n", scale, fixed(scene.options.water.scattering_per_m.y()),
                             fixed(scene.options.water.attenuation_per_m.y()), fixed(exposure), distance,
                             cell_cells(cell));
    }
  }
  result.json["datasets"] = rows;
  result.json["paper"] = nlohmann::json::object();  // the paper has no such table
  result.json["scenario"] = scenario_json(clear);
  result.json["method"] = {{"probe_distance_m", kProbeDistanceM},
                           {"turbidity_view_angle_deg", kTurbidityViewAngleDeg},
                           {"exposure_top_fraction", kExposureTopFraction},
                           {"exposure_target_level", kExposureTargetLevel},
                           {"example_width_px", kExampleWidthPx},
                           {"min_markers", clear_detector.options().board.min_markers},
                           {"clear_exposure", clear_exposure}};

  std::string images_md;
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
    images_md = fmt::format("Example images ({:g} m on the corner's diagonal, exposed as in (b), without sensor "
                            "noise, sRGB for viewing, {} px wide): in air ", kProbeDistanceM, kExampleWidthPx) +
                "(`" + result.figures[0] + "`), clear water (`" + result.figures[1] + "`), and the dyed, "
                "scattering water under the lamps above (`" + result.figures[2] + "`), the co-moving lights "
                "alone (`" + result.figures[3] + "`) and both (`" + result.figures[4] + "`), as in the "
                "paper's " + paper::ref(paper::Figure::kUnderwaterDataset) + ".\n\n";
  }

  std::string md;
  md += fmt::format(
      "Scenarios `{}` (clear water, lamps above) and `{}` (the paper's dyed and scattering water, lamps above "
      "and two co-moving lights). Images rendered at {} x {} px through the paper's fisheye from known camera "
      "poses aimed at the middle of the target's corner, with random roll; T_C_B measured by the production "
      "pipeline (ArUco, corners on the marker edges, joint board pose of all markers, min {} markers). "
      "Error = detected against true T_C_B (translation norm, rotation angle; mean / max over the views with "
      "a pose); corner error = RMS distance of the detected corners from the projection of the true ones. "
      "The paper has no such table; it states that the markers are hard to use in its turbid water, which "
      "is why it tracks from above the water.\n\n",
      clear.name, turbid.name, clear.camera.width_px, clear.camera.height_px,
      clear_detector.options().board.min_markers);
  md += "(a) Over distance and viewing angle (angle between the view direction and the corner's diagonal; "
        "views outside the tank or behind a face are left out), clear water, exposure " + fixed(clear_exposure) +
        " (set as in (b)):\n\n| distance [m] | angle [deg] | "
        "views | with pose | without pose (reason) | translation [mm] | rotation [deg] | corner error [px] |\n"
        "|---|---|---|---|---|---|---|---|\n" +
        table_a + "\n";
  md += "(b) Over turbidity: the dyed water's scattering coefficient b scaled (x1 = the `dyed_scattering` "
        "preset), absorption kept, so c = a + b; views " + fmt::format("{:g}", kTurbidityViewAngleDeg) +
        " deg off the diagonal; exposure set per water so that the brightest " +
        fmt::format("{:g} % of a probe view ({:g} m) sit at {:g} %", 100.0 * kExposureTopFraction, kProbeDistanceM,
                    100.0 * kExposureTargetLevel) +
        " of full scale:\n\n| b scale | b / c green [1/m] | "
        "exposure | distance [m] | views | with pose | without pose (reason) | translation [mm] | rotation [deg] | "
        "corner error [px] |\n|---|---|---|---|---|---|---|---|---|---|\n" +
        table_b + "\n";
  md += images_md;
  md += reading_the_tables(rows, result.json["cited"]);
  md += fmt::format("Commit {}.\n", git_commit());
  result.markdown = md;
  return result;
}

namespace {
ExperimentResult run_vision_accuracy_default(const ReproduceOptions& options) {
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

CAMSTICK_REGISTER_EXPERIMENT("V1", "Vision pipeline error over distance, viewing angle and turbidity",
                             run_vision_accuracy_default);

}  // namespace camstick::experiments
