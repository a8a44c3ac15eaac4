#include "drivers/formats/euroc.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <set>
#include <sstream>
#include <vector>

#include "core/errors.h"
#include "core/eval/statistics.h"
#include "core/fusion/groundtruth_csv.h"
#include "core/geometry/se3.h"
#include "core/io/atomic_file.h"
#include "core/io/dataset_io.h"
#include "core/io/text_input.h"
#include "core/io/yaml_map.h"
#include "core/stream/trajectory_lookup.h"

namespace camstick::drivers {
namespace {

constexpr const char* kPoseHeader =
    "#timestamp [ns],p_RS_R_x [m],p_RS_R_y [m],p_RS_R_z [m],q_RS_w [],q_RS_x [],q_RS_y [],q_RS_z []";
constexpr const char* kGroundTruthExtra =
    ",v_RS_R_x [m s^-1],v_RS_R_y [m s^-1],v_RS_R_z [m s^-1],b_w_RS_S_x [rad s^-1],b_w_RS_S_y [rad s^-1],"
    "b_w_RS_S_z [rad s^-1],b_a_RS_S_x [m s^-2],b_a_RS_S_y [m s^-2],b_a_RS_S_z [m s^-2]";

std::int64_t stamp_ns(double t_s, std::int64_t origin) { return origin + io::ns_from_seconds(t_s); }

std::string pose_csv(const Trajectory& poses, std::int64_t origin, bool ground_truth) {
  std::string out = std::string(kPoseHeader) + (ground_truth ? kGroundTruthExtra : "") + "\n";
  for (const StampedPose& s : poses) {
    Eigen::Quaterniond q(s.pose.linear());
    q.normalize();
    if (q.w() < 0.0) q.coeffs() *= -1.0;
    const Eigen::Vector3d& p = s.pose.translation();
    out += fmt::format("{},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g}", stamp_ns(s.t_s, origin), p.x(),
                       p.y(), p.z(), q.w(), q.x(), q.y(), q.z());
    out += ground_truth ? ",0,0,0,0,0,0,0,0,0\n" : "\n";
  }
  return out;
}

std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream in(line);
  for (std::string field; std::getline(in, field, ',');) fields.push_back(io::trim(field));
  return fields;
}

/// (ns, pose) rows of an EuRoC pose file (8 or more columns).
std::vector<std::pair<std::int64_t, Pose>> read_pose_csv(const std::filesystem::path& path) {
  std::vector<std::pair<std::int64_t, Pose>> rows;
  for (const io::TextLine& line : io::split_lines(io::read_file(path))) {
    const std::string text = io::trim(line.text);
    if (text.empty() || text[0] == '#') continue;
    const auto fields = split_csv(text);
    const auto where = [&] { return fmt::format("{}:{}: ", path.string(), line.number); };
    if (fields.size() < 8) {
      throw InputError(where() + fmt::format("{} columns (expected at least 8: timestamp [ns], p x y z, q w x y z)",
                                             fields.size()));
    }
    const auto ns = io::parse_integer(fields[0]);
    if (!ns || *ns < 0) throw InputError(where() + "timestamp '" + fields[0] + "' (expected integer ns)");
    double v[7];
    for (int i = 0; i < 7; ++i) {
      const auto value = io::parse_number(fields[static_cast<size_t>(i + 1)]);
      if (!value || !std::isfinite(*value)) {
        throw InputError(where() + fmt::format("column {} is '{}' (expected a finite number)", i + 2,
                                               fields[static_cast<size_t>(i + 1)]));
      }
      v[i] = *value;
    }
    const Eigen::Quaterniond q(v[3], v[4], v[5], v[6]);
    if (std::abs(q.norm() - 1.0) > kTumQuaternionNormTolerance) {
      throw InputError(where() + fmt::format("quaternion norm {:.9g} (expected 1 within {:g})", q.norm(),
                                             kTumQuaternionNormTolerance));
    }
    if (!rows.empty() && *ns <= rows.back().first) {
      throw InputError(where() + fmt::format("timestamp {} after {} (expected strictly increasing)", *ns,
                                             rows.back().first));
    }
    rows.push_back({*ns, se3::from_tq(Eigen::Vector3d(v[0], v[1], v[2]), q.normalized())});
  }
  return rows;
}

/// EuRoC's sensor.yaml keys (every sensor directory has one; camera, IMU and pose-sensor
/// keys): only T_BS is read, the pose of the sensor frame S in the body frame B.
const std::set<std::string> kEurocSensorKeys = {"sensor_type", "comment", "T_BS", "rate_hz", "resolution",
                                                "camera_model", "intrinsics", "distortion_model",
                                                "distortion_coefficients", "gyroscope_noise_density",
                                                "gyroscope_random_walk", "accelerometer_noise_density",
                                                "accelerometer_random_walk"};

/// T_BS of a sensor.yaml ("%YAML:1.0", then T_BS: {cols: 4, rows: 4, data: [16 numbers,
/// row-major]}): the camera's pose in the body frame, T_B_C (m).
Pose read_sensor_T_BS(const std::filesystem::path& path) {
  std::string text(io::strip_bom(io::read_file(path)));
  // EuRoC writes OpenCV's "%YAML:1.0", which YAML 1.2 refuses: blanked, keeping line numbers.
  if (text.rfind("%YAML:", 0) == 0) text.erase(0, std::min(text.find('\n'), text.size()));
  io::YamlMap top = io::YamlMap::parse(text, path.string());
  for (const auto& entry : top.node()) {
    const std::string key = entry.first.Scalar();
    if (!kEurocSensorKeys.count(key)) {
      top.fail(key, "an unknown key", "EuRoC's sensor.yaml keys (sensor_type, comment, T_BS, rate_hz, ...)");
    }
    if (key != "T_BS") top.raw(key);
  }
  io::YamlMap m = top.map("T_BS");
  m.integer("rows", 4, 4);
  m.integer("cols", 4, 4);
  const std::vector<double> v = m.numbers("data", 16);
  m.finish();
  top.finish();
  Eigen::Matrix4d M;
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) M(r, c) = v[static_cast<size_t>(4 * r + c)];
  }
  const Eigen::Matrix3d R = M.topLeftCorner<3, 3>();
  const double orthonormality = (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  if (orthonormality > 1e-6 || R.determinant() < 0.0 || M.row(3) != Eigen::RowVector4d(0, 0, 0, 1)) {
    top.fail("T_BS", fmt::format("not a rigid transform (|R^T R - I| = {:.2g}, last row [{} {} {} {}])",
                                 orthonormality, M(3, 0), M(3, 1), M(3, 2), M(3, 3)),
             "a rotation within 1e-6 and a last row [0 0 0 1]");
  }
  Pose T = Pose::Identity();
  // Orthonormalised: nine decimals leave ~1e-9 off a rotation.
  T.linear() = Eigen::Quaterniond(R).normalized().toRotationMatrix();
  T.translation() = M.topRightCorner<3, 1>();
  return T;
}

/// cam0/sensor.yaml of an export: camstick's ground truth is T_W_C, so the body frame is
/// the camera's (T_BS = I) and a reader that applies T_BS gets T_W_C back.
std::string camera_sensor_yaml(const Dataset& dataset) {
  std::string out = "%YAML:1.0\n---\n# Written by camstick export --euroc: state_groundtruth_estimate0 is the "
                    "camera's pose T_W_C,\n# so the body frame is the camera frame.\n";
  out += "sensor_type: camera\ncomment: camstick camera (the body frame of this export)\n";
  out += "T_BS:\n  cols: 4\n  rows: 4\n  data: [1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, "
         "0.0, 0.0, 1.0]\n";
  if (dataset.metadata.camera_hz > 0.0) out += fmt::format("rate_hz: {:.17g}\n", dataset.metadata.camera_hz);
  return out;
}

}  // namespace

EurocExport export_euroc(const Dataset& dataset, const Trajectory& ground_truth, const std::filesystem::path& dir) {
  const std::int64_t origin = dataset.metadata.time_origin_ns;
  const auto mav0 = dir / "mav0";
  EurocExport out;
  std::string cam = "#timestamp [ns],filename\n";
  for (const ImageStamp& image : dataset.images) {
    cam += fmt::format("{},{}\n", stamp_ns(image.t_s, origin), image.file);
    const auto png = dataset.directory / "images" / image.file;
    if (!dataset.directory.empty() && std::filesystem::exists(png)) {
      io::write_file_atomically(mav0 / "cam0/data" / image.file, io::read_file(png));
      ++out.images_copied;
    }
  }
  out.images = static_cast<long>(dataset.images.size());
  io::write_file_atomically(mav0 / "cam0/data.csv", cam);
  io::write_file_atomically(mav0 / "cam0/sensor.yaml", camera_sensor_yaml(dataset));
  io::write_file_atomically(mav0 / "controller_1/data.csv", pose_csv(dataset.controller_1, origin, false));
  io::write_file_atomically(mav0 / "controller_2/data.csv", pose_csv(dataset.controller_2, origin, false));
  io::write_file_atomically(mav0 / "state_groundtruth_estimate0/data.csv", pose_csv(ground_truth, origin, true));
  out.ground_truth = static_cast<long>(ground_truth.size());
  return out;
}

namespace {

/// state_groundtruth_estimate0 is the pose of EuRoC's body frame (its IMU) in the world,
/// T_W_S, at its own stamps. With cam0/sensor.yaml's T_BS (the camera in the body frame)
/// it becomes the camera truth T_W_C = T_W_S T_BS at the image stamps: the rows
/// themselves when they are at image stamps (camstick's exports), else T_W_S
/// interpolated between rows at most two median row intervals apart, times T_BS. Without T_BS it stays what it
/// is: truth/body_groundtruth.tum, not camera truth.
void store_ground_truth(Dataset& d, const std::vector<std::pair<std::int64_t, Pose>>& rows,
                        const std::filesystem::path& mav0, const std::function<double(std::int64_t)>& t) {
  const auto sensor = mav0 / "cam0/sensor.yaml";
  DatasetTruth truth;
  if (!std::filesystem::exists(sensor)) {
    Trajectory body;
    for (const auto& [ns, pose] : rows) body.push_back({t(ns), pose});
    truth.extra_files["body_groundtruth.tum"] =
        io::format_tum(body, "EuRoC state_groundtruth_estimate0: T_W_S of the body (IMU) frame S at its own stamps; "
                             "not the camera's pose (no mav0/cam0/sensor.yaml T_BS to convert it)");
    d.truth = std::move(truth);
    d.metadata.provenance["ground_truth"] =
        fmt::format("mav0/state_groundtruth_estimate0: {} poses of the body frame, kept as truth/body_groundtruth.tum; "
                    "no camera truth (no mav0/cam0/sensor.yaml T_BS)",
                    rows.size());
    return;
  }
  const Pose T_B_C = read_sensor_T_BS(sensor);
  Trajectory body, camera;
  for (const auto& [ns, pose] : rows) {
    body.push_back({t(ns), pose});
    camera.push_back({t(ns), pose * T_B_C});
  }
  std::set<std::int64_t> image_ns;
  for (const ImageStamp& image : d.images) image_ns.insert(io::ns_from_seconds(image.t_s));
  bool at_images = true;
  for (const auto& row : rows) at_images = at_images && image_ns.count(io::ns_from_seconds(t(row.first))) > 0;
  if (at_images) {
    truth.camera_at_images = camera;
    d.metadata.provenance["ground_truth"] =
        fmt::format("mav0/state_groundtruth_estimate0: {} body poses at image stamps, T_W_C = T_W_S T_BS with "
                    "mav0/cam0/sensor.yaml T_BS",
                    rows.size());
  } else {
    std::vector<double> intervals;
    for (size_t i = 1; i < body.size(); ++i) intervals.push_back(body[i].t_s - body[i - 1].t_s);
    const double max_gap_s = intervals.empty() ? 0.0 : 2.0 * compute_statistics(intervals).median;
    long without = 0;
    for (const ImageStamp& image : d.images) {
      // The measured frame is interpolated, then carried to the camera: the camera's own
      // path is not linear between the rows when the body turns.
      const Lookup l = pose_at(body, image.t_s, max_gap_s);
      if (l.ok()) truth.camera_at_images.push_back({image.t_s, l.T * T_B_C});
      else ++without;
    }
    d.metadata.provenance["ground_truth"] =
        fmt::format("mav0/state_groundtruth_estimate0: {} body poses, T_W_C = T_W_S T_BS with mav0/cam0/sensor.yaml "
                    "T_BS, interpolated at {} image stamps ({} images outside the ground truth or its gaps over "
                    "{:.6f} s)",
                    rows.size(), truth.camera_at_images.size(), without, max_gap_s);
  }
  d.truth = std::move(truth);
}

}  // namespace

Dataset import_euroc(const std::filesystem::path& dir) {
  const auto mav0 = dir / "mav0";
  if (!std::filesystem::is_directory(mav0)) {
    throw InputError(dir.string() + ": no mav0/ directory (expected the EuRoC layout)");
  }
  const auto controller_1 = read_pose_csv(mav0 / "controller_1/data.csv");
  const auto controller_2 = read_pose_csv(mav0 / "controller_2/data.csv");
  for (const char* name : {"controller_1", "controller_2"}) {
    const auto& rows = std::string(name) == "controller_1" ? controller_1 : controller_2;
    if (rows.empty()) {
      throw InputError((mav0 / name / "data.csv").string() +
                       ": no poses, only a header (expected the controller's poses: '#timestamp [ns], p x y z [m], q w "
                       "x y z')");
    }
  }
  const auto cam_csv = mav0 / "cam0/data.csv";
  std::vector<std::int64_t> image_ns;
  std::vector<std::string> image_files;
  if (std::filesystem::exists(cam_csv)) {
    for (const io::TextLine& line : io::split_lines(io::read_file(cam_csv))) {
      const std::string text = io::trim(line.text);
      if (text.empty() || text[0] == '#') continue;
      const auto fields = split_csv(text);
      const auto ns = fields.size() == 2 ? io::parse_integer(fields[0]) : std::nullopt;
      if (!ns || *ns < 0) {
        throw InputError(fmt::format("{}:{}: '{}' (expected 'timestamp [ns],filename')", cam_csv.string(),
                                     line.number, text));
      }
      image_ns.push_back(*ns);
      image_files.push_back(fields[1]);
    }
  }
  const auto truth_csv = mav0 / "state_groundtruth_estimate0/data.csv";
  const std::vector<std::pair<std::int64_t, Pose>> truth =
      std::filesystem::exists(truth_csv) ? read_pose_csv(truth_csv) : std::vector<std::pair<std::int64_t, Pose>>{};

  std::int64_t first = controller_1.empty() ? 0 : controller_1.front().first;
  for (const auto* rows : {&controller_1, &controller_2, &truth}) {
    if (!rows->empty()) first = std::min(first, rows->front().first);
  }
  if (!image_ns.empty()) first = std::min(first, image_ns.front());
  const std::int64_t origin = first >= 1000000000000000LL ? first / 1000000000LL * 1000000000LL : 0;
  const auto t = [&](std::int64_t ns) { return io::seconds_from_ns(ns - origin); };
  Dataset d;
  d.directory = dir;
  d.metadata.source = "euroc";
  d.metadata.time_origin_ns = origin;
  d.metadata.provenance = {{"euroc_directory", dir.string()}};
  for (const auto& [ns, pose] : controller_1) d.controller_1.push_back({t(ns), pose});
  for (const auto& [ns, pose] : controller_2) d.controller_2.push_back({t(ns), pose});
  for (size_t i = 0; i < image_ns.size(); ++i) {
    if (!d.images.empty() && !(t(image_ns[i]) > d.images.back().t_s)) {
      throw InputError(fmt::format("{}: image {} stamped {} ns, not after the previous one (expected increasing "
                                   "stamps)",
                                   cam_csv.string(), image_files[i], image_ns[i]));
    }
    d.images.push_back({t(image_ns[i]), image_files[i]});
  }
  if (!truth.empty()) store_ground_truth(d, truth, mav0, t);
  return d;
}

Trajectory ground_truth_at_images(const Dataset& dataset, std::string& source) {
  const auto fused = dataset.directory / "fused/groundtruth_per_image.csv";
  if (std::filesystem::exists(fused)) {
    Trajectory out;
    for (const fusion::GroundTruthRow& row : fusion::parse_groundtruth_csv(io::read_file(fused), fused.string())) {
      if (row.valid) out.push_back({row.t_s, row.T_W_C});
    }
    source = "the valid rows of " + fused.string() + " (camstick fuse)";
    return out;
  }
  if (dataset.truth && !dataset.truth->camera_at_images.empty()) {
    const std::string file = (dataset.directory / "truth/camera_at_images.tum").string();
    source = dataset.metadata.source == "simulation"
                 ? "the simulated truth " + file
                 : fmt::format("the ground truth imported with the dataset ({}; source {})", file,
                               dataset.metadata.source);
    return dataset.truth->camera_at_images;
  }
  throw InputError(dataset.directory.string() + ": no fused/groundtruth_per_image.csv and no camera truth in "
                                                "truth/camera_at_images.tum (expected `camstick fuse` to have run, a "
                                                "simulated dataset, or an import with the camera's ground truth)");
}

}  // namespace camstick::drivers
