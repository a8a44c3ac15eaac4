#include "core/io/dataset_io.h"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>

#include "core/errors.h"
#include "core/io/atomic_file.h"
#include "core/io/calibration_file.h"
#include "core/io/camera_yaml.h"
#include "core/io/imu_csv.h"
#include "core/io/optical_fix_csv.h"
#include "core/io/text_input.h"
#include "core/io/vision_files.h"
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

std::vector<ImuSample> Dataset::imu_stream() const {
  std::vector<ImuSample> stream;
  for (const auto& [device, samples] : imu) stream.insert(stream.end(), samples.begin(), samples.end());
  // Stable: the map's order puts the lower device first at equal stamps.
  std::stable_sort(stream.begin(), stream.end(), [](const ImuSample& a, const ImuSample& b) { return a.t_s < b.t_s; });
  return stream;
}

std::vector<PoseSample> Dataset::optical_fix_stream() const {
  std::vector<PoseSample> stream;
  for (const auto& [device, fixes] : optical_fixes) stream.insert(stream.end(), fixes.begin(), fixes.end());
  // Stable: the map's order puts device 1 first at equal stamps, as pose_stream() does.
  std::stable_sort(stream.begin(), stream.end(),
                   [](const PoseSample& a, const PoseSample& b) { return a.t_s < b.t_s; });
  return stream;
}

std::string EmbeddedScenario::text_with_file_lines() const {
  return std::string(static_cast<size_t>(std::max(0, first_line - 1)), '\n') + text;
}

YAML::Node EmbeddedScenario::section(const std::string& key) const {
  const YAML::Node node = root[key];
  return node ? node : YAML::Node();
}

namespace io {

// ---------------------------------------------------------------- images.csv

std::vector<ImageStamp> parse_images_csv(const std::string& raw_text, const std::string& source_name) {
  const std::vector<TextLine> lines = split_lines(raw_text);
  std::vector<ImageStamp> images;
  bool nanoseconds = false;
  bool header_seen = false;
  for (const TextLine& l : lines) {
    const std::string& line = l.text;
    if (!header_seen) {
      if (line == "timestamp_s,file" || line == "timestamp,file") {
        nanoseconds = false;
      } else if (line == "#timestamp [ns],filename") {
        nanoseconds = true;
      } else {
        throw InputError(
            fmt::format("{}:{}: header '{}' (expected 'timestamp_s,file', 'timestamp,file' or "
                        "'#timestamp [ns],filename')",
                        source_name, l.number, line));
      }
      header_seen = true;
      continue;
    }
    if (line.empty()) continue;
    const size_t comma = line.find(',');
    if (comma == std::string::npos) {
      throw InputError(fmt::format("{}:{}: '{}' (expected 'timestamp,file')", source_name, l.number, line));
    }
    const std::string stamp = trim(line.substr(0, comma));
    double t = 0.0;
    if (nanoseconds) {
      const auto ns = parse_integer(stamp);
      if (!ns || *ns < 0) {
        throw InputError(fmt::format("{}:{}: timestamp '{}' (expected a non-negative integer of nanoseconds)",
                                     source_name, l.number, stamp));
      }
      t = seconds_from_ns(*ns);
    } else {
      const auto value = parse_number(stamp);
      if (!value || !std::isfinite(*value)) {
        throw InputError(
            fmt::format("{}:{}: timestamp '{}' (expected a finite number of seconds)", source_name, l.number, stamp));
      }
      t = *value;
    }
    if (!images.empty() && !(t > images.back().t_s)) {
      throw InputError(fmt::format("{}:{}: timestamp {:.9f} after {:.9f} (expected strictly increasing)", source_name,
                                   l.number, t, images.back().t_s));
    }
    const std::string file = trim(line.substr(comma + 1));
    if (file.empty()) {
      throw InputError(fmt::format("{}:{}: no file name (expected 'timestamp,file')", source_name, l.number));
    }
    images.push_back({t, file});
  }
  if (!header_seen) {
    throw InputError(source_name + ":1: empty file (expected the header 'timestamp_s,file')");
  }
  return images;
}

std::string format_images_csv(const std::vector<ImageStamp>& images) {
  std::string out = "timestamp_s,file\n";
  for (const ImageStamp& image : images) out += fmt::format("{:.9f},{}\n", image.t_s, image.file);
  return out;
}

// ---------------------------------------------------------------- dataset.yaml

namespace {

const char* const kSimulationKeys[] = {"scenario_name",         "scenario_file",  "scenario_seed",
                                       "dataset_index",         "dataset_seed",   "duration_s",
                                       "tracker_noise_profile", "vision_profile", "not_delivered"};

EmbeddedScenario read_embedded_scenario(YamlMap& m, const std::string& text) {
  const YAML::Node node = m.raw("scenario");
  if (!node.IsScalar()) m.fail("scenario", "not a scalar", "the scenario text as a literal block 'scenario: |'");
  EmbeddedScenario s;
  s.text = node.Scalar();
  s.source = m.file();
  // A literal block ('|') keeps the scenario's lines as consecutive lines of dataset.yaml,
  // the first one after the indicator, so errors can name dataset.yaml's own lines.
  const YAML::Mark mark = node.Mark();
  if (mark.pos >= 0 && static_cast<size_t>(mark.pos) < text.size() && text[static_cast<size_t>(mark.pos)] == '|') {
    s.first_line = mark.line + 2;
  } else {
    s.source = m.file() + " (key 'scenario')";
  }
  s.root = YamlMap::parse(s.text_with_file_lines(), s.source).node();
  return s;
}

}  // namespace

DatasetMetadata parse_metadata(const std::string& text, const std::string& source_name) {
  YamlMap m = YamlMap::parse(text, source_name);
  DatasetMetadata d;
  d.source = m.string("source");
  d.camstick_version = m.string_or("camstick_version", "");
  d.commit = m.string_or("commit", "");
  d.time_origin_ns = m.integer_or("time_origin_ns", 0, 0);
  if (m.has("rates")) {
    YamlMap rates = m.map("rates");
    d.tracking_hz = rates.number_or("tracking_hz", 0.0, 0.0, 1e5);
    d.camera_hz = rates.number_or("camera_hz", 0.0, 0.0, 1e5);
    rates.finish();
  }
  if (m.has("camera")) d.camera = read_camera(m.map("camera"));
  if (m.has("stick")) {
    YamlMap stick = m.map("stick");
    d.stick = StickDesign{stick.pose("T_S_H1"), stick.pose("T_S_H2"), stick.pose("T_S_C")};
    stick.finish();
  }
  bool simulated = d.source == "simulation";
  for (const char* key : kSimulationKeys) simulated = simulated || m.has(key);
  if (simulated) {
    SimulationInfo s;
    s.scenario_name = m.string_or("scenario_name", "");
    s.scenario_file = m.string_or("scenario_file", "");
    s.scenario_seed = static_cast<std::uint64_t>(m.integer_or("scenario_seed", 0, 0));
    s.dataset_index = static_cast<int>(m.integer_or("dataset_index", 1, 1, 1000000));
    // The dataset seed is a full 64-bit value: read as unsigned, not through long.
    if (m.has("dataset_seed")) {
      const std::string seed = m.string("dataset_seed");
      const auto [ptr, ec] = std::from_chars(seed.data(), seed.data() + seed.size(), s.dataset_seed);
      if (ec != std::errc() || ptr != seed.data() + seed.size()) {
        m.fail("dataset_seed", "'" + seed + "'", "an unsigned 64-bit integer");
      }
    }
    s.duration_s = m.number_or("duration_s", 0.0, 0.0, 1e9);
    s.tracker_noise_profile = m.string_or("tracker_noise_profile", "");
    s.vision_profile = m.string_or("vision_profile", "");
    if (m.has("not_delivered")) {
      YamlMap counts = m.map("not_delivered");
      for (const auto& entry : counts.node()) {
        const std::string reason = entry.first.Scalar();
        s.not_delivered[reason] = counts.integer(reason, 0);
      }
      counts.finish();
    }
    d.simulation = std::move(s);
  }
  if (m.has("scenario")) d.scenario = read_embedded_scenario(m, text);
  if (m.has("provenance")) {
    YamlMap provenance = m.map("provenance");
    for (const auto& entry : provenance.node()) {
      const std::string key = entry.first.Scalar();
      d.provenance[key] = provenance.string(key);
    }
    provenance.finish();
  }
  m.finish();
  return d;
}

std::string format_metadata(const DatasetMetadata& d) {
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  out << YAML::BeginMap;
  out << YAML::Key << "source" << YAML::Value << d.source;
  if (!d.camstick_version.empty()) out << YAML::Key << "camstick_version" << YAML::Value << d.camstick_version;
  if (!d.commit.empty()) out << YAML::Key << "commit" << YAML::Value << d.commit;
  if (d.time_origin_ns != 0) out << YAML::Key << "time_origin_ns" << YAML::Value << d.time_origin_ns;
  if (const auto* s = d.simulation ? &*d.simulation : nullptr) {
    out << YAML::Key << "scenario_name" << YAML::Value << s->scenario_name;
    out << YAML::Key << "scenario_file" << YAML::Value << s->scenario_file;
    out << YAML::Key << "scenario_seed" << YAML::Value << s->scenario_seed;
    out << YAML::Key << "dataset_index" << YAML::Value << s->dataset_index;
    out << YAML::Key << "dataset_seed" << YAML::Value << s->dataset_seed;
    out << YAML::Key << "duration_s" << YAML::Value << s->duration_s;
  }
  if (d.tracking_hz > 0.0 || d.camera_hz > 0.0) {
    out << YAML::Key << "rates" << YAML::Value << YAML::BeginMap;
    out << YAML::Key << "tracking_hz" << YAML::Value << d.tracking_hz;
    out << YAML::Key << "camera_hz" << YAML::Value << d.camera_hz;
    out << YAML::EndMap;
  }
  if (d.camera) {
    out << YAML::Key << "camera" << YAML::Value;
    emit_camera(out, *d.camera);
  }
  if (d.stick) {
    out << YAML::Key << "stick" << YAML::Value << YAML::BeginMap;
    out << YAML::Key << "T_S_H1" << YAML::Value;
    emit_pose(out, d.stick->T_S_H1);
    out << YAML::Key << "T_S_H2" << YAML::Value;
    emit_pose(out, d.stick->T_S_H2);
    out << YAML::Key << "T_S_C" << YAML::Value;
    emit_pose(out, d.stick->T_S_C);
    out << YAML::EndMap;
  }
  if (const auto* s = d.simulation ? &*d.simulation : nullptr) {
    out << YAML::Key << "tracker_noise_profile" << YAML::Value << s->tracker_noise_profile;
    out << YAML::Key << "vision_profile" << YAML::Value << s->vision_profile;
    out << YAML::Key << "not_delivered" << YAML::Value << YAML::BeginMap;
    for (const auto& [reason, count] : s->not_delivered) out << YAML::Key << reason << YAML::Value << count;
    out << YAML::EndMap;
  }
  if (!d.provenance.empty()) {
    out << YAML::Key << "provenance" << YAML::Value << YAML::BeginMap;
    for (const auto& [key, value] : d.provenance) out << YAML::Key << key << YAML::Value << value;
    out << YAML::EndMap;
  }
  if (d.scenario) out << YAML::Key << "scenario" << YAML::Value << YAML::Literal << d.scenario->text;
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

// ---------------------------------------------------------------- the directory

namespace {

/// Optional TUM file: absent is empty.
Trajectory read_optional_tum(const std::filesystem::path& path) {
  return std::filesystem::exists(path) ? read_tum(path) : Trajectory{};
}

DatasetTruth read_truth(const std::filesystem::path& truth_dir) {
  DatasetTruth truth;
  truth.controller_1 = read_optional_tum(truth_dir / "controller_1.tum");
  truth.controller_2 = read_optional_tum(truth_dir / "controller_2.tum");
  truth.camera = read_optional_tum(truth_dir / "camera.tum");
  truth.camera_at_images = read_optional_tum(truth_dir / "camera_at_images.tum");
  if (std::filesystem::exists(truth_dir / "handeye.yaml")) {
    // The calibration file (docs/files.md), holding the true X_1, X_2 and T_W_B.
    const CalibrationFile handeye = read_calibration(truth_dir / "handeye.yaml");
    truth.T_H1_C = handeye.T_H1_C;
    truth.T_H2_C = handeye.T_H2_C;
    truth.has_handeye = true;
    if (handeye.T_W_B) {
      truth.T_W_B = *handeye.T_W_B;
      truth.has_target = true;
    }
  }
  if (!truth.has_target && std::filesystem::exists(truth_dir / "target.yaml")) {
    YamlMap target = YamlMap::load_file((truth_dir / "target.yaml").string());
    truth.T_W_B = target.pose("T_W_B");
    truth.has_target = true;
    target.finish();
  }
  return truth;
}

std::string target_yaml(const Pose& T_W_B) {
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  out << YAML::BeginMap << YAML::Key << "T_W_B" << YAML::Value;
  emit_pose(out, T_W_B);
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

void write_truth(const DatasetTruth& truth, const std::filesystem::path& dir, const std::string& origin) {
  const auto tum = [&](const char* name, const Trajectory& t, const std::string& what) {
    if (!t.empty()) write_tum(dir / name, t, what + "; " + origin);
  };
  tum("controller_1.tum", truth.controller_1, "true T_W_H1");
  tum("controller_2.tum", truth.controller_2, "true T_W_H2");
  tum("camera.tum", truth.camera, "true T_W_C");
  tum("camera_at_images.tum", truth.camera_at_images, "true T_W_C at the image stamps' true exposure times");
  for (const auto& [name, content] : truth.extra_files) write_file_atomically(dir / name, content);
  if (truth.has_handeye) {
    CalibrationFile handeye;
    handeye.T_H1_C = truth.T_H1_C;
    handeye.T_H2_C = truth.T_H2_C;
    if (truth.has_target) handeye.T_W_B = truth.T_W_B;
    handeye.method = "truth";
    write_calibration(dir / "handeye.yaml", handeye);
  }
  if (truth.has_target) write_file_atomically(dir / "target.yaml", target_yaml(truth.T_W_B));
}

/// tracking/imu_<d>.csv for the devices 0, 1, 2; any other imu_*.csv is an error, not
/// a stream silently left out.
std::map<int, std::vector<ImuSample>> read_imu_streams(const std::filesystem::path& tracking_dir) {
  std::map<int, std::vector<ImuSample>> streams;
  if (!std::filesystem::is_directory(tracking_dir)) return streams;
  for (const auto& entry : std::filesystem::directory_iterator(tracking_dir)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("imu_", 0) != 0 || entry.path().extension() != ".csv") continue;
    const std::string device = name.substr(4, name.size() - 8);
    if (device != "0" && device != "1" && device != "2") {
      throw InputError(entry.path().string() + ": unknown IMU stream (expected imu_0.csv, imu_1.csv or imu_2.csv)");
    }
    streams[device[0] - '0'] = parse_imu_csv(read_file(entry.path()), device[0] - '0', entry.path().string());
  }
  return streams;
}

/// tracking/optical_<d>.csv for the controllers 1, 2; any other optical_*.csv is an error.
std::map<int, std::vector<PoseSample>> read_optical_fixes(const std::filesystem::path& tracking_dir) {
  std::map<int, std::vector<PoseSample>> fixes;
  if (!std::filesystem::is_directory(tracking_dir)) return fixes;
  for (const auto& entry : std::filesystem::directory_iterator(tracking_dir)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("optical_", 0) != 0 || entry.path().extension() != ".csv") continue;
    const std::string device = name.substr(8, name.size() - 12);
    if (device != "1" && device != "2") {
      throw InputError(entry.path().string() +
                       ": unknown optical-fix stream (expected optical_1.csv or optical_2.csv)");
    }
    fixes[device[0] - '0'] = parse_optical_fix_csv(read_file(entry.path()), device[0] - '0', entry.path().string());
  }
  return fixes;
}

}  // namespace

Dataset load_dataset(const std::filesystem::path& directory) {
  if (!std::filesystem::is_directory(directory)) {
    throw InputError(directory.string() + ": not a directory (expected a dataset directory)");
  }
  Dataset d;
  d.directory = directory;
  const auto metadata_path = directory / "dataset.yaml";
  d.metadata = parse_metadata(read_file(metadata_path), metadata_path.string());
  d.controller_1 = read_tum(directory / "tracking/controller_1.tum");
  d.controller_2 = read_tum(directory / "tracking/controller_2.tum");
  d.target_in_camera = load_vision_files(directory / "vision").target_in_camera;
  const auto images_path = directory / "images/images.csv";
  if (std::filesystem::exists(images_path)) d.images = parse_images_csv(read_file(images_path), images_path.string());
  d.imu = read_imu_streams(directory / "tracking");
  d.optical_fixes = read_optical_fixes(directory / "tracking");
  if (std::filesystem::is_directory(directory / "truth")) d.truth = read_truth(directory / "truth");
  return d;
}

void write_dataset(const Dataset& d, const std::filesystem::path& dir, const std::string& origin) {
  // Validated when written: dataset.yaml (its embedded scenario included) must load back.
  const std::string metadata = format_metadata(d.metadata);
  parse_metadata(metadata, (dir / "dataset.yaml").string());
  write_tum(dir / "tracking/controller_1.tum", d.controller_1, "measured T_W_H1; " + origin);
  write_tum(dir / "tracking/controller_2.tum", d.controller_2, "measured T_W_H2; " + origin);
  if (!d.target_in_camera.empty() || std::filesystem::exists(dir / "vision/target_in_camera.tum")) {
    VisionFiles vision;
    vision.target_in_camera = d.target_in_camera;
    vision.target_in_camera_header = "measured T_C_B; " + origin;
    write_vision_files(vision, dir / "vision");
  }
  for (const auto& [device, samples] : d.imu) {
    write_file_atomically(dir / fmt::format("tracking/imu_{}.csv", device),
                          format_imu_csv(samples, fmt::format("IMU of device {}; {}", device, origin)));
  }
  for (const auto& [device, fixes] : d.optical_fixes) {
    write_file_atomically(dir / fmt::format("tracking/optical_{}.csv", device),
                          format_optical_fix_csv(fixes, fmt::format("optical fixes of controller {} (T_W_H{}); {}",
                                                                    device, device, origin)));
  }
  if (!d.images.empty()) write_file_atomically(dir / "images/images.csv", format_images_csv(d.images));
  if (d.truth) write_truth(*d.truth, dir / "truth", origin);
  // Last: a dataset.yaml names a directory whose other files are complete.
  write_file_atomically(dir / "dataset.yaml", metadata);
}

}  // namespace io
}  // namespace camstick
