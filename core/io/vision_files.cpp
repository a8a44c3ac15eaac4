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

std::string format_covariance_csv(const std::vector<std::pair<double, Matrix6d>>& covariances) {
  std::string out = "t_s";
  for (int r = 0; r < 6; ++r) {
    for (int c = 0; c < 6; ++c) out += fmt::format(",c{}{}", r, c);
  }
  out += "\n";
  for (const auto& [t, C] : covariances) {
    out += fmt::format("{:.9f}", t);
    for (int r = 0; r < 6; ++r) {
      for (int c = 0; c < 6; ++c) out += fmt::format(",{:.9e}", C(r, c));
    }
    out += "\n";
  }
  return out;
}

std::vector<std::pair<double, Matrix6d>> parse_covariance_csv(const std::string& text, const std::string& source_name) {
  std::vector<std::pair<double, Matrix6d>> out;
  std::istringstream in(text);
  std::string line;
  int line_number = 0;
  const std::string header = format_covariance_csv({});
  while (std::getline(in, line)) {
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line_number == 1) {
      if (line + "\n" != header) {
        throw InputError(fmt::format("{}:1: header '{}' (expected t_s,c00,...,c55)", source_name, line));
      }
      continue;
    }
    if (line.empty()) continue;
    std::vector<double> values;
    std::istringstream fields(line);
    for (std::string field; std::getline(fields, field, ',');) {
      const std::optional<double> v = parse_number(field);
      if (!v) {
        throw InputError(fmt::format("{}:{}: '{}' is not a number (expected t_s and 36 covariance entries)",
                                     source_name, line_number, field));
      }
      values.push_back(*v);
    }
    if (values.size() != 37) {
      throw InputError(fmt::format("{}:{}: {} fields (expected 37: t_s and 36 covariance entries)", source_name,
                                   line_number, values.size()));
    }
    Matrix6d C;
    for (int k = 0; k < 36; ++k) C(k / 6, k % 6) = values[static_cast<size_t>(k) + 1];
    out.emplace_back(values[0], C);
  }
  return out;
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
