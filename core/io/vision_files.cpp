#include "core/io/vision_files.h"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <sstream>

#include "core/errors.h"
#include "core/io/atomic_file.h"
#include "core/io/text_input.h"
#include "core/io/tum.h"
#include "core/io/yaml_map.h"

namespace camstick::io {
namespace {

constexpr const char* kPoses = "target_in_camera.tum";
constexpr const char* kCovariances = "target_in_camera_covariance.csv";
constexpr const char* kDetection = "detection.yaml";
constexpr const char* kRefinedTarget = "target_refined.yaml";

std::string detection_yaml(const DetectionCounts& d) {
  YAML::Emitter out;
  out << YAML::BeginMap;
  out << YAML::Key << "images" << YAML::Value << d.images;
  out << YAML::Key << "detected" << YAML::Value << d.detected;
  out << YAML::Key << "skipped" << YAML::Value << YAML::BeginMap;
  for (const auto& [reason, count] : d.skipped) out << YAML::Key << reason << YAML::Value << count;
  out << YAML::EndMap;
  out << YAML::Key << "corner_rms_px" << YAML::Value << YAML::Flow << YAML::BeginMap;
  out << YAML::Key << "mean" << YAML::Value << d.corner_rms_px_mean;
  out << YAML::Key << "median" << YAML::Value << d.corner_rms_px_median;
  out << YAML::Key << "max" << YAML::Value << d.corner_rms_px_max;
  out << YAML::EndMap;
  out << YAML::Key << "target" << YAML::Value
      << (d.target_refined ? "refined (vision/target_refined.yaml)" : "as given");
  if (d.refinement) {
    out << YAML::Key << "refinement" << YAML::Value << YAML::Flow << YAML::BeginMap;
    out << YAML::Key << "images_used" << YAML::Value << d.refinement->images_used;
    out << YAML::Key << "rms_px_before" << YAML::Value << d.refinement->rms_px_before;
    out << YAML::Key << "rms_px_after" << YAML::Value << d.refinement->rms_px_after;
    out << YAML::EndMap;
  }
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

DetectionCounts parse_detection_yaml(const std::filesystem::path& path) {
  YamlMap m = YamlMap::load_file(path.string());
  DetectionCounts d;
  d.images = m.integer("images", 0);
  d.detected = m.integer("detected", 0);
  YamlMap skipped = m.map("skipped");
  for (const auto& entry : skipped.node()) {
    const std::string reason = entry.first.as<std::string>();
    d.skipped[reason] = skipped.integer(reason, 0);
  }
  skipped.finish();
  YamlMap rms = m.map("corner_rms_px");
  d.corner_rms_px_mean = rms.number("mean");
  d.corner_rms_px_median = rms.number("median");
  d.corner_rms_px_max = rms.number("max");
  rms.finish();
  d.target_refined = m.choice("target", {"as given", "refined (vision/target_refined.yaml)"}) != "as given";
  if (m.has("refinement")) {
    YamlMap r = m.map("refinement");
    d.refinement = DetectionCounts::Refinement{r.integer("images_used", 0), r.number("rms_px_before", 0.0),
                                               r.number("rms_px_after", 0.0)};
    r.finish();
  }
  m.finish();
  return d;
}

}  // namespace

const std::vector<std::string>& vision_file_names() {
  static const std::vector<std::string> names = {kPoses, kCovariances, kDetection, kRefinedTarget};
  return names;
}

void write_vision_files(const VisionFiles& files, const std::filesystem::path& dir) {
  write_tum(dir / kPoses, files.target_in_camera, files.target_in_camera_header);
  if (!files.covariances.empty()) write_file_atomically(dir / kCovariances, format_covariance_csv(files.covariances));
  if (files.detection) write_file_atomically(dir / kDetection, detection_yaml(*files.detection));
  if (files.refined_target_yaml) write_file_atomically(dir / kRefinedTarget, *files.refined_target_yaml);
}

VisionFiles load_vision_files(const std::filesystem::path& dir) {
  VisionFiles files;
  if (std::filesystem::exists(dir / kPoses)) files.target_in_camera = read_tum(dir / kPoses);
  if (std::filesystem::exists(dir / kCovariances)) {
    files.covariances = parse_covariance_csv(read_file(dir / kCovariances), (dir / kCovariances).string());
  }
  if (std::filesystem::exists(dir / kDetection)) files.detection = parse_detection_yaml(dir / kDetection);
  if (std::filesystem::exists(dir / kRefinedTarget)) files.refined_target_yaml = read_file(dir / kRefinedTarget);
  return files;
}

}  // namespace camstick::io
