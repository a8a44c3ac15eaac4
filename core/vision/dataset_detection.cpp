#include "core/vision/dataset_detection.h"

#include <limits>

#include <fmt/format.h>

#include <opencv2/imgcodecs.hpp>

#include "core/errors.h"
#include "core/io/counts_text.h"
#include "core/system/interrupt.h"
#include "core/vision/target_yaml.h"

namespace camstick::vision {

DatasetDetectionReport detect_dataset(const Dataset& dataset, const TargetModel& target, const FisheyeCamera& camera,
                                      const DatasetDetectionOptions& options) {
  const std::filesystem::path& directory = dataset.directory;
  const auto csv = directory / "images" / "images.csv";
  const std::vector<ImageStamp>& stamps = dataset.images;
  if (stamps.empty()) throw InputError(csv.string() + ": lists no images (expected at least one image to detect in)");
  const TargetDetector detector(target, camera, options.detection);

  DatasetDetectionReport report;
  std::vector<FrameDetection> frames;
  frames.reserve(stamps.size());
  for (const ImageStamp& stamp : stamps) {
    system::throw_if_interrupted();  // Ctrl-C: stop between images
    const auto path = directory / "images" / stamp.file;
    if (!std::filesystem::exists(path)) {
      throw InputError(fmt::format("{}: missing image listed in {} (run `camstick render` for simulated datasets)",
                                   path.string(), csv.string()));
    }
    const cv::Mat gray = cv::imread(path.string(), cv::IMREAD_GRAYSCALE);
    if (gray.empty())
      throw InputError(path.string() + ": not a readable image (expected PNG or another OpenCV format)");
    frames.push_back(detector.detect({gray.cols, gray.rows, gray.data, gray.step}, path.string()));
  }
  report.images = static_cast<long>(stamps.size());

  TargetModel used = target;
  if (options.refine_target) {
    std::vector<RefinementImage> images;
    // The refinement needs start poses only: a pose the drawing fits too poorly for the
    // covariance gate still starts it (the gate judges the poses of the refined target).
    BoardPoseOptions ungated = options.detection.board;
    ungated.max_translation_sigma_m = ungated.max_rotation_sigma_deg = std::numeric_limits<double>::infinity();
    for (const FrameDetection& f : frames) {
      if (f.board.pose) {
        images.push_back({f.markers, f.board.pose->T_C_B});
      } else if (f.board.rejection == "covariance_bound") {
        const BoardPoseResult start = estimate_board_pose(f.markers, target, camera, ungated);
        if (start.pose) images.push_back({f.markers, start.pose->T_C_B});
      }
    }
    report.refinement = refine_target(images, target, camera, options.refinement);
    used = report.refinement->target;
    for (FrameDetection& f : frames) f.board = estimate_board_pose(f.markers, used, camera, options.detection.board);
    report.files.refined_target_yaml =
        format_target_yaml(used, fmt::format("target refined over {} images of {} (camstick detect --refine-target); "
                                             "corner RMS {:.3f} px before, {:.3f} px after",
                                             report.refinement->images_used, directory.string(),
                                             report.refinement->rms_px_before, report.refinement->rms_px_after));
  }

  Trajectory poses;
  std::vector<std::pair<double, Matrix6d>> covariances;
  std::vector<double> rms;
  for (size_t i = 0; i < frames.size(); ++i) {
    const FrameDetection& f = frames[i];
    if (!f.board.pose) {
      ++report.skipped[f.board.rejection];
      continue;
    }
    poses.push_back({stamps[i].t_s, f.board.pose->T_C_B});
    covariances.emplace_back(stamps[i].t_s, f.board.pose->covariance);
    rms.push_back(f.board.pose->rms_px);
  }
  report.detected = static_cast<long>(poses.size());
  report.corner_rms_px = compute_statistics(rms);
  if (poses.empty()) {
    throw InputError(
        fmt::format("{}: the target was found in none of the {} images (skipped: {}; expected the "
                    "target in view of at least one image)",
                    directory.string(), report.images, io::counts_text(report.skipped)));
  }
  report.files.target_in_camera_header =
      fmt::format("T_C_B from images (camstick detect, dictionary {}, {} of {} images)", used.dictionary,
                  report.detected, report.images);
  report.files.target_in_camera = std::move(poses);
  report.files.covariances = std::move(covariances);
  io::DetectionCounts counts;
  counts.images = report.images;
  counts.detected = report.detected;
  counts.skipped = report.skipped;
  counts.corner_rms_px_mean = report.corner_rms_px.mean;
  counts.corner_rms_px_median = report.corner_rms_px.median;
  counts.corner_rms_px_max = report.corner_rms_px.max;
  counts.target_refined = options.refine_target;
  if (report.refinement) {
    counts.refinement = io::DetectionCounts::Refinement{
        report.refinement->images_used, report.refinement->rms_px_before, report.refinement->rms_px_after};
  }
  report.files.detection = counts;
  return report;
}

}  // namespace camstick::vision
