#pragma once
/// `camstick render`: the images of a simulated dataset from its true camera poses. The
/// scenario is recovered from dataset.yaml (its `scenario` key holds the scenario text),
/// so its `target:` and `render:` sections decide what is drawn; images/images.csv gives
/// the stamps and file names and truth/camera_at_images.tum the pose T_W_C of each.
/// Each image is written as an 8-bit BGR PNG (encoding as render.sensor says) into the
/// directory the caller names: the CLI passes the staging directory of the dataset's
/// images/ output set (core/io/output_set.h), so all images appear at once.
#include <filesystem>
#include <cstdint>
#include <functional>
#include <string>

#include "core/io/dataset.h"
#include "render/fisheye_renderer.h"
#include "sim/scenario.h"

namespace camstick::render {

struct DatasetRenderOptions {
  long limit = 0;  ///< render only the first `limit` images (0 = all)
  /// Called after each image with (index, count); for progress lines.
  std::function<void(long, long)> progress;
};

struct DatasetRenderReport {
  long images = 0;          ///< images rendered
  long target_in_view = 0;  ///< of them, with at least one marker fully in view
};

/// The scenario embedded in a loaded dataset's dataset.yaml (InputError naming
/// dataset.yaml:LINE when absent or malformed).
sim::Scenario dataset_scenario(const Dataset& dataset);

/// Number of poses T_W_C from which at least one target marker is in view: all four
/// corners inside the image, its printed side facing the camera.
long count_target_in_view(const FisheyeCamera& camera, const RenderScene& scene, const std::vector<Pose>& T_W_C);

/// InputError "WHERE: the target (T_W_B) is in view in none of the N images ..." when
/// count_target_in_view is 0 for `T_W_C`.
void require_target_in_view(const FisheyeCamera& camera, const RenderScene& scene, const std::vector<Pose>& T_W_C,
                            const std::string& where);

/// Renders the poses T_W_C in order, image i with its own noise pattern from the dataset
/// seed and its index (sim::stream_seed(dataset_seed, "render.noise", i)), so that a
/// dataset's images are the same whichever command renders them; `visit(i, view)` sees
/// each view (valid until the next). Stops between images on Ctrl-C (system::Interrupted).
void render_views(const FisheyeCamera& camera, const RenderScene& scene, const std::vector<Pose>& T_W_C,
                  std::uint64_t dataset_seed, const std::function<void(size_t, const ImageView&)>& visit);

/// Renders the images of the dataset `directory` into `images_directory` (file names of
/// images/images.csv). InputError when the dataset has no truth, its stamps and truth
/// disagree, its scenario has no target, or the target is in view in none of the images.
DatasetRenderReport render_dataset(const std::filesystem::path& directory, const DatasetRenderOptions& options,
                                   const std::filesystem::path& images_directory);

/// PNG bytes of a rendered view (BGRA buffer to BGR).
std::string encode_png(const ImageView& view);

}  // namespace camstick::render
