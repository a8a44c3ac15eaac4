#include "core/io/dataset.h"

#include <fmt/format.h>

#include <charconv>
#include <sstream>

#include "core/errors.h"
#include "core/io/atomic_file.h"
#include "core/io/camera_yaml.h"
#include "core/io/yaml_map.h"

namespace camstick {

std::vector<PoseSample> Dataset::pose_stream() const {
  std::vector<PoseSample> stream;
  stream.reserve(controller_1.size() + controller_2.size());
  size_t i = 0, j = 0;
  while (i < controller_1.size() || j < controller_2.size()) {
    const bool take_first =
        j >= controller_2.size() || (i < controller_1.size() && controller_1[i].t_s <= controller_2[j].t_s);
    const StampedPose& s = take_first ? controller_1[i++] : controller_2[j++];
    stream.push_back({s.t_s, take_first ? 1 : 2, s.pose, std::nullopt, true});
  }
  return stream;
}

namespace io {

std::vector<ImageStamp> parse_images_csv(const std::string& text, const std::string& source_name) {
  std::vector<ImageStamp> images;
  std::istringstream lines(text);
  std::string line;
  int line_number = 0;
  while (std::getline(lines, line)) {
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line_number == 1) {
      if (line != "timestamp_s,file") {
        throw InputError(fmt::format("{}:1: header '{}' (expected 'timestamp_s,file')", source_name, line));
      }
      continue;
    }
    if (line.empty()) continue;
    const size_t comma = line.find(',');
    if (comma == std::string::npos) {
      throw InputError(fmt::format("{}:{}: '{}' (expected 'timestamp_s,file')", source_name, line_number, line));
    }
    double t = 0.0;
    const char* begin = line.data();
    auto [ptr, ec] = std::from_chars(begin, begin + comma, t);
    if (ec != std::errc() || ptr != begin + comma || !std::isfinite(t)) {
      throw InputError(fmt::format("{}:{}: timestamp '{}' (expected a finite number of seconds)",
                                   source_name, line_number, line.substr(0, comma)));
    }
    if (!images.empty() && !(t > images.back().t_s)) {
      throw InputError(fmt::format("{}:{}: timestamp {:.9f} after {:.9f} (expected strictly increasing)",
                                   source_name, line_number, t, images.back().t_s));
    }
    images.push_back({t, line.substr(comma + 1)});
  }
  return images;
}

std::string format_images_csv(const std::vector<ImageStamp>& images) {
  std::string out = "timestamp_s,file\n";
  for (const ImageStamp& image : images) out += fmt::format("{:.9f},{}\n", image.t_s, image.file);
  return out;
}

namespace {

Pose read_pose_file(const std::filesystem::path& path, const std::string& key) {
  // Other keys of the file are allowed: finish() is not called.
  return YamlMap::load_file(path.string()).pose(key);
}

}  // namespace

Dataset load_dataset(const std::filesystem::path& directory) {
  if (!std::filesystem::is_directory(directory)) {
    throw InputError(directory.string() + ": not a directory (expected a dataset directory)");
  }
  Dataset d;
  d.directory = directory;
  const auto metadata_path = directory / "dataset.yaml";
  d.metadata_yaml = read_file(metadata_path);
  {
    const YamlMap metadata = YamlMap::parse(d.metadata_yaml, metadata_path.string());
    const YAML::Node& node = metadata.node();
    // dataset.yaml is written by several producers (simulator, drivers); only the keys
    // that commands need are read here, each strictly.
    if (node["camera"]) d.camera = read_camera(YamlMap(node["camera"], metadata_path.string(), "camera"));
    if (node["rates"]) {
      YamlMap rates(node["rates"], metadata_path.string(), "rates");
      d.tracking_hz = rates.number_or("tracking_hz", 0.0, 0.0, 1e5);
      d.camera_hz = rates.number_or("camera_hz", 0.0, 0.0, 1e5);
    }
  }
  d.controller_1 = read_tum(directory / "tracking/controller_1.tum");
  d.controller_2 = read_tum(directory / "tracking/controller_2.tum");
  if (std::filesystem::exists(directory / "vision/target_in_camera.tum")) {
    d.target_in_camera = read_tum(directory / "vision/target_in_camera.tum");
  }
  if (std::filesystem::exists(directory / "images/images.csv")) {
    d.images = parse_images_csv(read_file(directory / "images/images.csv"),
                                (directory / "images/images.csv").string());
  }
  const auto truth_dir = directory / "truth";
  if (std::filesystem::is_directory(truth_dir)) {
    DatasetTruth truth;
    truth.controller_1 = read_tum(truth_dir / "controller_1.tum");
    truth.controller_2 = read_tum(truth_dir / "controller_2.tum");
    truth.camera = read_tum(truth_dir / "camera.tum");
    if (std::filesystem::exists(truth_dir / "camera_at_images.tum")) {
      truth.camera_at_images = read_tum(truth_dir / "camera_at_images.tum");
    }
    truth.T_H1_C = read_pose_file(truth_dir / "handeye.yaml", "T_H1_C");
    truth.T_H2_C = read_pose_file(truth_dir / "handeye.yaml", "T_H2_C");
    truth.T_W_B = read_pose_file(truth_dir / "target.yaml", "T_W_B");
    d.truth = std::move(truth);
  }
  return d;
}

}  // namespace io
}  // namespace camstick
