#include "drivers/formats/euroc.h"

#include <fmt/format.h>

#include <cmath>
#include <sstream>
#include <vector>

#include "core/errors.h"
#include "core/fusion/groundtruth_csv.h"
#include "core/geometry/se3.h"
#include "core/io/atomic_file.h"
#include "core/io/dataset_io.h"
#include "core/io/text_input.h"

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
  io::write_file_atomically(mav0 / "controller_1/data.csv", pose_csv(dataset.controller_1, origin, false));
  io::write_file_atomically(mav0 / "controller_2/data.csv", pose_csv(dataset.controller_2, origin, false));
  io::write_file_atomically(mav0 / "state_groundtruth_estimate0/data.csv", pose_csv(ground_truth, origin, true));
  out.ground_truth = static_cast<long>(ground_truth.size());
  return out;
}

Dataset import_euroc(const std::filesystem::path& dir) {
  const auto mav0 = dir / "mav0";
  if (!std::filesystem::is_directory(mav0)) {
    throw InputError(dir.string() + ": no mav0/ directory (expected the EuRoC layout)");
  }
  const auto controller_1 = read_pose_csv(mav0 / "controller_1/data.csv");
  const auto controller_2 = read_pose_csv(mav0 / "controller_2/data.csv");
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
  if (!truth.empty()) {
    DatasetTruth dt;
    for (const auto& [ns, pose] : truth) dt.camera_at_images.push_back({t(ns), pose});
    d.truth = std::move(dt);
    d.metadata.provenance["ground_truth"] = "mav0/state_groundtruth_estimate0 (T_W_C at image stamps)";
  }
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
    source = "the simulated truth " + (dataset.directory / "truth/camera_at_images.tum").string();
    return dataset.truth->camera_at_images;
  }
  throw InputError(dataset.directory.string() + ": no fused/groundtruth_per_image.csv and no truth (expected "
                                                "`camstick fuse` to have run, or a simulated dataset)");
}

}  // namespace camstick::drivers
