#pragma once
// A small recorded-looking dataset, written as camstick writes one (core/io/dataset_io.h),
// for the ROS 2 export and import tests: two controllers at 250 Hz on a smooth motion, IMUs
// of devices 0, 1 and 2 at 1 kHz, images with PNGs of distinct pixels and file names that
// are not their index, camera intrinsics, and camstick fuse's two files. Absolute stamps
// near 1.7e9 s (a time origin with nanoseconds) make every ns count.
#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "core/fusion/groundtruth_csv.h"
#include "core/io/atomic_file.h"
#include "core/io/dataset_io.h"
#include "core/io/tum.h"

namespace camstick::ros2::testing {

struct FixtureOptions {
  double duration_s = 2.0;
  int images = 12;
  bool pngs = true;
  int png_missing_every = 0;  ///< > 0: every n-th image (from the second) has no PNG
  bool camera = true;
  bool fused = true;
  std::int64_t time_origin_ns = 1'703'549'740'123'456'789;
};

inline Pose fixture_pose(double t, int device) {
  Pose T = Pose::Identity();
  const double s = device == 1 ? 1.0 : -0.7;
  T.translation() =
      Eigen::Vector3d(0.4 * std::sin(0.9 * t) + 0.1 * device, 0.3 * std::cos(1.3 * t * s), 1.1 + 0.05 * t);
  T.linear() = (Eigen::AngleAxisd(0.8 * std::sin(t) * s, Eigen::Vector3d(1, 2, 3).normalized()) *
                Eigen::AngleAxisd(2.5 + device, Eigen::Vector3d::UnitZ()))
                   .toRotationMatrix();
  return T;
}

/// Writes the dataset into `dir` and returns it.
inline std::filesystem::path write_fixture_dataset(const std::filesystem::path& dir, const FixtureOptions& o = {}) {
  Dataset d;
  d.metadata.source = "rosbag2";
  d.metadata.time_origin_ns = o.time_origin_ns;
  d.metadata.tracking_hz = 250;
  d.metadata.camera_hz = 6;
  d.metadata.provenance = {{"recording", "fixture"}, {"note", "a: colon, and ü"}};
  if (o.camera) {
    FisheyeCamera c;
    c.width_px = 16;
    c.height_px = 12;
    c.fx_px = 7.25;
    c.fy_px = 7.5;
    c.cx_px = 7.75;
    c.cy_px = 5.5;
    c.distortion = {0.01, -0.002, 0.0003, -0.00004};
    d.metadata.camera = c;
  }
  // Stamps with a few ns of jitter, as a recorder's are.
  const int n = static_cast<int>(o.duration_s * 250);
  for (int i = 0; i < n; ++i) {
    const double t1 = 0.004 * i + 1e-9 * ((i * 37) % 11);
    const double t2 = 0.004 * i + 0.002 + 1e-9 * ((i * 53) % 7);
    d.controller_1.push_back({std::round(t1 * 1e9) * 1e-9, fixture_pose(t1, 1)});
    d.controller_2.push_back({std::round(t2 * 1e9) * 1e-9, fixture_pose(t2, 2)});
  }
  for (int device = 0; device <= 2; ++device) {
    for (int i = 0; i < n * 4; ++i) {
      const double t = std::round((0.001 * i + 0.0003 * device) * 1e9) * 1e-9;
      d.imu[device].push_back(ImuSample{t, device, Eigen::Vector3d(0.1 * std::sin(t), -0.2, 0.3 + device),
                                        Eigen::Vector3d(0.01 * i, 0.5 * std::cos(t), 9.81)});
    }
  }
  std::vector<fusion::CameraEstimate> estimates;
  for (int i = 0; i < o.images; ++i) {
    const double t = std::round((0.1 + i * o.duration_s * 0.8 / o.images) * 1e9 + i) * 1e-9;
    d.images.push_back({t, fmt::format("frame_{:04d}.png", 3 * i + 5)});
    fusion::CameraEstimate e;
    e.t_s = t;
    e.T_W_C = fixture_pose(t, 1) * fixture_pose(0.3, 2);
    e.covariance = Matrix6d::Identity() * (1e-6 + 1e-8 * i);
    e.covariance(0, 4) = e.covariance(4, 0) = 2e-8;
    e.valid = i % 4 != 1;
    e.status = e.valid ? fusion::CameraEstimate::Status::kValid : fusion::CameraEstimate::Status::kTimedOut;
    estimates.push_back(e);
  }
  io::write_dataset(d, dir, "test fixture");
  if (o.pngs) {
    for (int i = 0; i < o.images; ++i) {
      if (o.png_missing_every > 0 && i % o.png_missing_every == 1) continue;
      cv::Mat image(12, 16, CV_8UC3);
      for (int r = 0; r < image.rows; ++r) {
        for (int c = 0; c < image.cols; ++c) image.at<cv::Vec3b>(r, c) = cv::Vec3b(i * 20, r * 20, c * 15);
      }
      cv::imwrite((dir / "images" / d.images[i].file).string(), image);
    }
  }
  if (o.fused) {
    io::write_file_atomically(dir / "fused/groundtruth_per_image.csv",
                              fusion::format_groundtruth_csv(d.images, estimates));
    Trajectory camera;
    for (std::size_t i = 0; i < d.controller_1.size(); i += 5) {
      camera.push_back({d.controller_1[i].t_s, d.controller_1[i].pose * fixture_pose(0.3, 2)});
    }
    io::write_tum(dir / "fused/camera.tum", camera, "fused T_W_C (test fixture)");
  }
  return dir;
}

}  // namespace camstick::ros2::testing
