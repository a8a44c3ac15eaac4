// camstick import and export as a user runs them: a simulated dataset goes out as EuRoC
// and comes back identical (stamps to the ns, poses to 1e-9), a libsurvive recording
// written from the same dataset in libsurvive's line format imports to the same poses
// (plain and gzip), camera intrinsics come from Kalibr and OpenCV files, and a malformed
// recording line is exit 2 with file:line.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <zlib.h>

#include <fmt/format.h>

#include "core/geometry/pose_ops.h"
#include "core/io/atomic_file.h"
#include "core/io/dataset_io.h"
#include "core/io/tum.h"
#include "tests/support/run_camstick.h"
#include "tests/support/scenario_text.h"
#include "tests/support/temp_dir.h"

namespace camstick {
namespace {

using testing::CommandRun;
using ::testing::HasSubstr;

CommandRun run(const std::string& arguments) { return testing::run_camstick(arguments); }

/// paper_square.yaml, one 4 s dataset: about 1000 samples per controller and 30 images.
std::filesystem::path simulate(const testing::TempDir& dir) {
  std::string s = testing::scenario_text("paper_square.yaml");
  s = testing::replaced(s, "count: 5", "count: 1");
  s = testing::replaced(s, "durations_s: [112, 124, 131, 138, 119]", "durations_s: [4]");
  const auto scenario = dir.path() / "scenario.yaml";
  io::write_file_atomically(scenario, s);
  const CommandRun r = run("simulate " + scenario.string() + " --out " + (dir.path() / "d").string() + " --dataset 1");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  return dir.path() / "d";
}

std::int64_t ns(double t_s) { return std::llround(t_s * 1e9); }

/// Same stamps to the ns and poses within `tolerance` (m, and rad of the rotation).
void expect_same(const Trajectory& a, const Trajectory& b, double tolerance, const std::string& what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  ASSERT_FALSE(a.empty()) << what;
  for (size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(ns(a[i].t_s), ns(b[i].t_s)) << what << " sample " << i;
    const PoseError e = pose_error(a[i].pose, b[i].pose);
    ASSERT_LT(e.translation_m, tolerance) << what << " sample " << i;
    ASSERT_LT(e.rotation_rad, tolerance) << what << " sample " << i;
  }
}

TEST(ImportExport, DatasetToEurocAndBackIsExact) {
  const testing::TempDir dir;
  const auto dataset = simulate(dir);
  const CommandRun out = run("export " + dataset.string() + " --euroc " + (dir.path() / "euroc").string() + " --tum " +
                             (dir.path() / "gt.tum").string());
  ASSERT_EQ(out.exit_code, 0) << out.output;
  // No fuse has run: the ground truth is the simulated truth, and the output says so.
  EXPECT_THAT(out.output, HasSubstr("from the simulated truth"));
  EXPECT_THAT(io::read_file(dir.path() / "euroc/mav0/cam0/data.csv"), HasSubstr("#timestamp [ns],filename\n"));
  EXPECT_THAT(io::read_file(dir.path() / "euroc/mav0/state_groundtruth_estimate0/data.csv"),
              HasSubstr("#timestamp [ns],p_RS_R_x [m],p_RS_R_y [m],p_RS_R_z [m],q_RS_w [],q_RS_x [],q_RS_y [],"
                        "q_RS_z [],v_RS_R_x [m s^-1]"));
  const CommandRun back = run("import " + (dir.path() / "euroc").string() + " --out " + (dir.path() / "e").string());
  ASSERT_EQ(back.exit_code, 0) << back.output;
  const Dataset a = io::load_dataset(dataset), b = io::load_dataset(dir.path() / "e");
  expect_same(a.controller_1, b.controller_1, 1e-9, "controller 1");
  expect_same(a.controller_2, b.controller_2, 1e-9, "controller 2");
  ASSERT_TRUE(a.truth && b.truth);
  expect_same(a.truth->camera_at_images, b.truth->camera_at_images, 1e-9, "ground truth");
  ASSERT_EQ(a.images.size(), b.images.size());
  for (size_t i = 0; i < a.images.size(); ++i) {
    EXPECT_EQ(ns(a.images[i].t_s), ns(b.images[i].t_s));
    EXPECT_EQ(a.images[i].file, b.images[i].file);
  }
  expect_same(a.truth->camera_at_images, io::read_tum(dir.path() / "gt.tum"), 1e-9, "tum export");
  // The imported dataset runs through calibrate's and fuse's loader unchanged.
  EXPECT_EQ(b.metadata.source, "euroc");
}

/// The dataset's controllers as a libsurvive recording (WM0, WM1) with the other line
/// kinds a recording holds (a VELOCITY per WM0 pose, a T20 POSE every 10th); values with
/// 12 decimals, so the import is exact to 1e-9 (rounding moves each value by <= 5e-13).
std::string recording_of(const Dataset& d) {
  std::string text = "0.000000 INFO LOG survive-cli 1.0\r\n0.000010 OPTION record s out.rec\r\n";
  text += "0.000100 0 LH_POSE 1.0 2.0 3.0 1.0 0.0 0.0 0.0\r\n";
  const auto line = [](double t, const char* object, const Pose& T) {
    const Eigen::Quaterniond q(T.linear());
    const Eigen::Vector3d& p = T.translation();
    return fmt::format("{:.12f} {} POSE {:.12f} {:.12f} {:.12f} {:.12f} {:.12f} {:.12f} {:.12f}\r\n", t, object, p.x(),
                       p.y(), p.z(), q.w(), q.x(), q.y(), q.z());
  };
  long i = 0;
  for (const PoseSample& s : d.pose_stream()) {
    text += line(s.t_s, s.device == 1 ? "WM0" : "WM1", s.T_W_H);
    if (s.device != 1) continue;
    text += fmt::format("{:.6f} WM0 VELOCITY 0.1 0.2 0.3 0.0 0.0 0.0\r\n", s.t_s);
    if (i++ % 10 == 0) text += line(s.t_s, "T20", Pose::Identity());
  }
  return text;
}

TEST(ImportExport, LibsurviveRecordingImportsTheSamePoses) {
  const testing::TempDir dir;
  const Dataset d = io::load_dataset(simulate(dir));
  const auto rec = dir.path() / "run.rec";
  io::write_file_atomically(rec, recording_of(d));
  const CommandRun r = run("import " + rec.string() + " --out " + (dir.path() / "r").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const long n = static_cast<long>(d.controller_1.size());
  // Every line not imported is counted by kind.
  EXPECT_THAT(r.output, HasSubstr(fmt::format("skipped {}: INFO 1; LH_POSE 1; OPTION 1; POSE of T20 {}; VELOCITY {}",
                                              3 + (n + 9) / 10 + n, (n + 9) / 10, n)));
  const Dataset back = io::load_dataset(dir.path() / "r");
  EXPECT_EQ(back.metadata.source, "libsurvive");
  expect_same(d.controller_1, back.controller_1, 1e-9, "WM0");
  expect_same(d.controller_2, back.controller_2, 1e-9, "WM1");
  // The same recording gzip-compressed (.rec.gz, as survive-cli --record x.rec.gz writes).
  const auto gz = dir.path() / "run.rec.gz";
  gzFile gzip = gzopen(gz.c_str(), "wb");
  ASSERT_NE(gzip, nullptr);
  const std::string text = io::read_file(rec);
  ASSERT_EQ(gzwrite(gzip, text.data(), static_cast<unsigned>(text.size())), static_cast<int>(text.size()));
  ASSERT_EQ(gzclose(gzip), Z_OK);
  const CommandRun z = run("import " + gz.string() + " --out " + (dir.path() / "z").string() + " --objects WM1,WM0");
  ASSERT_EQ(z.exit_code, 0) << z.output;
  const Dataset swapped = io::load_dataset(dir.path() / "z");
  expect_same(d.controller_2, swapped.controller_1, 1e-9, "WM1 as controller 1");
}

TEST(ImportExport, MalformedRecordingLinesAreNamed) {
  const testing::TempDir dir;
  const auto rec = dir.path() / "bad.rec";
  io::write_file_atomically(rec,
                            "0.1 WM0 POSE 0 0 0 1 0 0 0\r\n0.2 WM1 POSE 0 0 0 1 0 0 0\r\n"
                            "0.3 WM0 POSE 0 0 x 1 0 0 0\r\n");
  CommandRun r = run("import " + rec.string() + " --out " + (dir.path() / "o").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("bad.rec:3: field 6 is 'x' (expected a finite number)"));
  io::write_file_atomically(rec, "0.1 WM0 POSE 0 0 0 1 0 0 0\r\n0.2 WM1 POSE 0 0 0 1 0 0\r\n");
  r = run("import " + rec.string() + " --out " + (dir.path() / "o").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("bad.rec:2: POSE line of WM1 has 9 fields (expected 10"));
  // A quaternion beyond the normalisation tolerance.
  io::write_file_atomically(rec, "0.1 WM0 POSE 0 0 0 1.01 0 0 0\r\n0.2 WM1 POSE 0 0 0 1 0 0 0\r\n");
  r = run("import " + rec.string() + " --out " + (dir.path() / "o").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("bad.rec:1: quaternion norm 1.01 (expected 1 within 0.001)"));
  // Objects that are not there: the error lists those that are.
  io::write_file_atomically(rec, "0.1 WM0 POSE 0 0 0 1 0 0 0\r\n0.2 T20 POSE 0 0 0 1 0 0 0\r\n");
  r = run("import " + rec.string() + " --out " + (dir.path() / "o").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("no POSE or EXTERNAL_POSE line of object 'WM1' (expected --objects to name two of "
                                  "the objects with pose lines: T20 POSE (1) WM0 POSE (1))"));
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "o/dataset.yaml"));
}

TEST(ImportExport, CameraIntrinsicsFromKalibrAndOpenCv) {
  const testing::TempDir dir;
  const auto rec = dir.path() / "r.rec";
  io::write_file_atomically(rec, "0.1 WM0 POSE 0 0 0 1 0 0 0\n0.1 WM1 POSE 0 0 0 1 0 0 0\n");
  const auto kalibr = dir.path() / "camchain.yaml";
  io::write_file_atomically(kalibr,
                            "cam0:\n  camera_model: pinhole\n  distortion_model: equidistant\n"
                            "  intrinsics: [655.5, 655.7, 799.1, 600.2]\n"
                            "  distortion_coeffs: [-0.013, 0.021, -0.011, 0.002]\n"
                            "  resolution: [1600, 1200]\n  rostopic: /cam0/image_raw\n  cam_overlaps: []\n");
  const auto opencv = dir.path() / "fisheye.yml";
  io::write_file_atomically(opencv,
                            "%YAML:1.0\n---\nimage_width: 1600\nimage_height: 1200\n"
                            "camera_matrix: !!opencv-matrix\n   rows: 3\n   cols: 3\n   dt: d\n"
                            "   data: [ 655.5, 0., 799.1, 0., 655.7, 600.2, 0., 0., 1. ]\n"
                            "distortion_coefficients: !!opencv-matrix\n   rows: 4\n   cols: 1\n   dt: d\n"
                            "   data: [ -0.013, 0.021, -0.011, 0.002 ]\n");
  for (const auto& file : {kalibr, opencv}) {
    const auto out = dir.path() / ("d_" + file.filename().string());
    const CommandRun r = run("import " + rec.string() + " --out " + out.string() + " --camera " + file.string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const Dataset d = io::load_dataset(out);
    ASSERT_TRUE(d.metadata.camera);
    const FisheyeCamera& c = *d.metadata.camera;
    EXPECT_EQ(c.width_px, 1600);
    EXPECT_EQ(c.height_px, 1200);
    EXPECT_EQ(c.fx_px, 655.5);
    EXPECT_EQ(c.fy_px, 655.7);
    EXPECT_EQ(c.cx_px, 799.1);
    EXPECT_EQ(c.cy_px, 600.2);
    EXPECT_EQ(c.distortion[0], -0.013);
    EXPECT_EQ(c.distortion[3], 0.002);
  }
  // Another distortion model is refused by name, with its line.
  io::write_file_atomically(kalibr, testing::replaced(io::read_file(kalibr), "equidistant", "radtan"));
  const CommandRun bad =
      run("import " + rec.string() + " --out " + (dir.path() / "x").string() + " --camera " + kalibr.string());
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  EXPECT_THAT(bad.output, HasSubstr("camchain.yaml:3: key 'cam0.distortion_model' is 'radtan' (expected one of: "
                                    "equidistant)"));
}

}  // namespace
}  // namespace camstick
