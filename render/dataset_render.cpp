#include "render/dataset_render.h"

#include <fmt/format.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/errors.h"
#include "core/io/atomic_file.h"
#include "core/io/dataset_io.h"
#include "core/io/tum.h"
#include "core/system/interrupt.h"
#include "render/scenario_scene.h"
#include "sim/random_streams.h"

namespace camstick::render {

sim::Scenario dataset_scenario(const Dataset& dataset) {
  const auto& embedded = dataset.metadata.scenario;
  if (!embedded) {
    throw InputError((dataset.directory / "dataset.yaml").string() +
                     ": no 'scenario' key (expected the scenario text of a simulated dataset)");
  }
  // Parsed from text with dataset.yaml's line numbers, so errors name dataset.yaml:LINE.
  sim::Scenario scenario = sim::parse_scenario(embedded->text_with_file_lines(), embedded->source);
  scenario.source_text = embedded->text;
  return scenario;
}

long count_target_in_view(const FisheyeCamera& camera, const RenderScene& scene, const std::vector<Pose>& T_W_C) {
  long count = 0;
  for (const Pose& T : T_W_C) {
    const Pose T_C_B = T.inverse() * scene.T_W_B;
    for (const vision::MarkerPlacement& marker : scene.target.markers) {
      const Eigen::Vector3d p_M_C = (T_C_B * marker.T_B_M).inverse().translation();
      if (!(p_M_C.z() > 0.0)) continue;  // seen from behind
      bool all = true;
      for (const Eigen::Vector3d& p_B : scene.target.corners_B(marker)) all = all && camera.project(T_C_B * p_B);
      if (all) {
        ++count;
        break;
      }
    }
  }
  return count;
}

void require_target_in_view(const FisheyeCamera& camera, const RenderScene& scene, const std::vector<Pose>& T_W_C,
                            const std::string& where) {
  if (count_target_in_view(camera, scene, T_W_C) > 0) return;
  throw InputError(
      fmt::format("{}: the target (T_W_B) is in view in none of the {} images (expected the camera to "
                  "see at least one marker; check T_W_B and the motion)",
                  where, T_W_C.size()));
}

void render_views(const FisheyeCamera& camera, const RenderScene& scene, const std::vector<Pose>& T_W_C,
                  std::uint64_t dataset_seed, const std::function<void(size_t, const ImageView&)>& visit) {
  FisheyeRenderer renderer(camera, scene);
  for (size_t i = 0; i < T_W_C.size(); ++i) {
    system::throw_if_interrupted();  // Ctrl-C: stop between images
    const auto seed = static_cast<std::uint32_t>(sim::stream_seed(dataset_seed, "render.noise", static_cast<int>(i)));
    visit(i, renderer.render(T_W_C[i], seed));
  }
}

std::string encode_png(const ImageView& view) {
  const cv::Mat bgra(view.height, view.width, CV_8UC4, const_cast<std::uint8_t*>(view.bgra));
  cv::Mat bgr;
  cv::cvtColor(bgra, bgr, cv::COLOR_BGRA2BGR);
  std::vector<unsigned char> bytes;
  if (!cv::imencode(".png", bgr, bytes)) throw std::runtime_error("PNG encoding failed");
  return std::string(bytes.begin(), bytes.end());
}

DatasetRenderReport render_dataset(const std::filesystem::path& directory, const DatasetRenderOptions& options,
                                   const std::filesystem::path& images_directory) {
  const Dataset dataset = io::load_dataset(directory);
  const sim::Scenario scenario = dataset_scenario(dataset);
  const RenderScene scene = make_render_scene(scenario);
  if (!dataset.truth || dataset.truth->camera_at_images.empty()) {
    throw InputError((directory / "truth" / "camera_at_images.tum").string() +
                     ": missing or empty (expected the true camera poses of a simulated dataset)");
  }
  const Trajectory& truth = dataset.truth->camera_at_images;
  if (truth.size() != dataset.images.size()) {
    throw InputError(fmt::format("{}: {} images but {} true camera poses (expected one pose per image)",
                                 directory.string(), dataset.images.size(), truth.size()));
  }
  for (size_t i = 0; i < truth.size(); ++i) {
    if (std::abs(truth[i].t_s - dataset.images[i].t_s) > 1e-6) {
      throw InputError(
          fmt::format("{}: image {} is stamped {:.6f} s but its true pose {:.6f} s (expected equal stamps)",
                      directory.string(), dataset.images[i].file, dataset.images[i].t_s, truth[i].t_s));
    }
  }
  const FisheyeCamera camera = dataset.metadata.camera ? *dataset.metadata.camera : scenario.camera;
  const long count = options.limit > 0 ? std::min<long>(options.limit, static_cast<long>(truth.size()))
                                       : static_cast<long>(truth.size());
  std::vector<Pose> poses;
  for (long i = 0; i < count; ++i) poses.push_back(truth[static_cast<size_t>(i)].pose);
  DatasetRenderReport report;
  require_target_in_view(camera, scene, poses, fmt::format("{} (scenario '{}')", directory.string(), scenario.name));
  report.target_in_view = count_target_in_view(camera, scene, poses);
  const std::uint64_t dataset_seed = dataset.metadata.simulation ? dataset.metadata.simulation->dataset_seed : 0;
  render_views(camera, scene, poses, dataset_seed, [&](size_t i, const ImageView& view) {
    io::write_file_atomically(images_directory / dataset.images[i].file, encode_png(view));
    ++report.images;
    if (options.progress) options.progress(static_cast<long>(i) + 1, count);
  });
  return report;
}

}  // namespace camstick::render
