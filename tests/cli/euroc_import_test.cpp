// EuRoC directories as the dataset ships them, through `camstick import`: the ground truth
// state_groundtruth_estimate0 is the body (IMU) frame at 200 Hz, not at the image stamps.
// With mav0/cam0/sensor.yaml (EuRoC's "%YAML:1.0" file with T_BS) it becomes the camera
// truth T_W_S T_BS at the image stamps, checked against the motion's closed form; without
// it, it is kept as body truth and nothing calls it camera truth; a pose sensor file with
// only its header is refused; export names imported truth as imported.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fmt/format.h>

#include "core/geometry/pose_ops.h"
#include "core/geometry/se3.h"
#include "core/io/atomic_file.h"
#include "core/io/dataset_io.h"
#include "core/io/tum.h"
#include "tests/support/run_camstick.h"
#include "tests/support/temp_dir.h"

namespace camstick {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;
using testing::CommandRun;

constexpr std::int64_t kStart = 1403636579000000000LL;  // a EuRoC-like absolute stamp (ns)
constexpr std::int64_t kMs = 1000000;

/// The body's motion: translation linear in time, rotation at a constant rate about a
/// fixed body axis, so that linear interpolation and slerp between samples are exact.
Pose T_W_S(std::int64_t ns) {
  const double t = static_cast<double>(ns - kStart) * 1e-9;
  Vector6d xi = Vector6d::Zero();
  xi.tail<3>() = Eigen::Vector3d(0.2, -0.1, 0.4) * t;
  Pose T = se3::from_tq(Eigen::Vector3d(0.5, -1.0, 1.2), Eigen::Quaterniond(0.9, 0.1, -0.3, 0.2).normalized()) *
           se3::exp(xi);
  T.translation() = Eigen::Vector3d(0.5, -1.0, 1.2) + t * Eigen::Vector3d(0.3, 0.1, -0.05);
  return T;
}

/// EuRoC's cam0 extrinsic of its machine-hall sequences (T_BS, row-major).
const double kTBS[16] = {0.0148655429818, -0.999880929698, 0.00414029679422, -0.0216401454975,
                         0.999557249008,  0.0149672133247, 0.025715529948,   -0.064676986768,
                         -0.0257744366974, 0.00375618835797, 0.999660727178, 0.00981073058949,
                         0.0,              0.0,             0.0,              1.0};

Eigen::Matrix4d tbs() {
  Eigen::Matrix4d M;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) M(r, c) = kTBS[4 * r + c];
  return M;
}

std::string pose_row(std::int64_t ns, const Pose& T, bool ground_truth) {
  const Eigen::Quaterniond q(T.linear());
  const Eigen::Vector3d& p = T.translation();
  return fmt::format("{},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g}{}\n", ns, p.x(), p.y(), p.z(), q.w(),
                     q.x(), q.y(), q.z(), ground_truth ? ",0,0,0,0,0,0,0,0,0" : "");
}

/// mav0/ with two controllers at 100 Hz over 3 s, cam0 at 20 Hz (3 ms after the grid),
/// the ground truth at 200 Hz from 0.5 s to 2.5 s, and (when `sensor_yaml`) cam0's
/// sensor.yaml.
void write_euroc(const std::filesystem::path& dir, bool sensor_yaml) {
  const auto mav0 = dir / "mav0";
  const std::string header = "#timestamp [ns],p_RS_R_x [m],p_RS_R_y [m],p_RS_R_z [m],q_RS_w [],q_RS_x [],q_RS_y [],"
                             "q_RS_z []\n";
  std::string c1 = header, c2 = header, cam = "#timestamp [ns],filename\n", gt = header;
  for (std::int64_t ms = 0; ms < 3000; ms += 10) {
    const std::int64_t ns = kStart + ms * kMs;
    c1 += pose_row(ns, T_W_S(ns), false);
    c2 += pose_row(ns, T_W_S(ns) * se3::from_tq(Eigen::Vector3d(0.2, 0, 0), Eigen::Quaterniond::Identity()), false);
    if (ms % 50 == 0) cam += fmt::format("{},{}.png\n", ns + 3 * kMs, ns + 3 * kMs);
  }
  for (std::int64_t ms = 500; ms <= 2500; ms += 5) gt += pose_row(kStart + ms * kMs, T_W_S(kStart + ms * kMs), true);
  io::write_file_atomically(mav0 / "controller_1/data.csv", c1);
  io::write_file_atomically(mav0 / "controller_2/data.csv", c2);
  io::write_file_atomically(mav0 / "cam0/data.csv", cam);
  io::write_file_atomically(mav0 / "state_groundtruth_estimate0/data.csv", gt);
  if (sensor_yaml) {
    std::string yaml = "%YAML:1.0\n---\n# cam0 of the test rig\nsensor_type: camera\ncomment: test camera\n\n"
                       "T_BS:\n  cols: 4\n  rows: 4\n  data: [";
    for (int i = 0; i < 16; ++i) yaml += fmt::format("{}{:.12g}", i ? ", " : "", kTBS[i]);
    yaml += "]\n\nrate_hz: 20\nresolution: [752, 480]\ncamera_model: pinhole\n"
            "intrinsics: [458.654, 457.296, 367.215, 248.375]\ndistortion_model: radial-tangential\n"
            "distortion_coefficients: [-0.28340811, 0.07395907, 0.00019359, 1.76187114e-05]\n";
    io::write_file_atomically(mav0 / "cam0/sensor.yaml", yaml);
  }
}

CommandRun run(const std::vector<std::string>& arguments) { return testing::run_camstick(arguments); }

TEST(EurocImport, BodyGroundTruthBecomesCameraTruthWithSensorYamlsExtrinsic) {
  const testing::TempDir dir;
  write_euroc(dir.path() / "euroc", true);
  const CommandRun c = run({"import", (dir.path() / "euroc").string(), "--out", (dir.path() / "d").string()});
  ASSERT_EQ(c.exit_code, 0) << c.output;
  // Images at 3 ms past every 50 ms: those in [0.5, 2.5] s of ground truth are 40.
  EXPECT_THAT(c.output, HasSubstr("T_W_C = T_W_S T_BS with mav0/cam0/sensor.yaml T_BS, interpolated at 40 image "
                                  "stamps (20 images outside the ground truth or its gaps over 0.010000 s)"));
  const Dataset d = io::load_dataset(dir.path() / "d");
  ASSERT_TRUE(d.truth);
  ASSERT_EQ(d.truth->camera_at_images.size(), 40u);
  // The camera truth in closed form: T_W_C(t) = T_W_S(t) T_BS at the image's own stamp.
  // Tolerance: T_BS's rotation as printed (12 digits) is orthonormal only to `eps`, and
  // the importer orthonormalises it.
  const Eigen::Matrix3d R = tbs().topLeftCorner<3, 3>();
  const double eps = (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  Pose T_B_C = Pose::Identity();
  T_B_C.matrix() = tbs();
  for (const StampedPose& s : d.truth->camera_at_images) {
    const std::int64_t ns = d.metadata.time_origin_ns + std::llround(s.t_s * 1e9);
    const Eigen::Matrix4d expected = T_W_S(ns).matrix() * T_B_C.matrix();
    ASSERT_LT((s.pose.matrix() - expected).cwiseAbs().maxCoeff(), 10 * eps + 1e-10) << ns;
  }
  // export names it as imported, not as simulated.
  const CommandRun e = run({"export", (dir.path() / "d").string(), "--tum", (dir.path() / "gt.tum").string()});
  ASSERT_EQ(e.exit_code, 0) << e.output;
  EXPECT_THAT(e.output, HasSubstr("from the ground truth imported with the dataset"));
  EXPECT_THAT(e.output, Not(HasSubstr("simulated")));
  // evaluate has a camera truth but no calibration: the truth comparison is left out, said so.
  const CommandRun v = run({"evaluate", (dir.path() / "d").string(), "--no-figures"});
  ASSERT_EQ(v.exit_code, 0) << v.output;
  EXPECT_THAT(v.output, HasSubstr("tracking rate 100.000 Hz (median interval of controller 1's 300 stamps"));
  EXPECT_THAT(v.output, HasSubstr("left out: errors against the truth: needs a hand-eye calibration (--calib)"));
}

TEST(EurocImport, WithoutTheExtrinsicTheBodyTruthIsKeptAsBodyTruth) {
  const testing::TempDir dir;
  write_euroc(dir.path() / "euroc", false);
  const CommandRun c = run({"import", (dir.path() / "euroc").string(), "--out", (dir.path() / "d").string()});
  ASSERT_EQ(c.exit_code, 0) << c.output;
  EXPECT_THAT(c.output, HasSubstr("0 camera ground-truth poses"));
  EXPECT_THAT(c.output, HasSubstr("401 poses of the body frame, kept as truth/body_groundtruth.tum; no camera truth"));
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "d/truth/camera_at_images.tum"));
  const Trajectory body = io::read_tum(dir.path() / "d/truth/body_groundtruth.tum");
  ASSERT_EQ(body.size(), 401u);
  EXPECT_LT(pose_error(body[10].pose, T_W_S(kStart + 550 * kMs)).translation_m, 1e-12);
  const CommandRun e = run({"export", (dir.path() / "d").string(), "--tum", (dir.path() / "gt.tum").string()});
  EXPECT_EQ(e.exit_code, 2) << e.output;
  EXPECT_THAT(e.output, HasSubstr("no camera truth in truth/camera_at_images.tum"));
}

TEST(EurocImport, APoseSensorWithOnlyItsHeaderIsRefused) {
  const testing::TempDir dir;
  write_euroc(dir.path() / "euroc", true);
  io::write_file_atomically(dir.path() / "euroc/mav0/controller_1/data.csv",
                            "#timestamp [ns],p_RS_R_x [m],p_RS_R_y [m],p_RS_R_z [m],q_RS_w [],q_RS_x [],q_RS_y [],"
                            "q_RS_z []\n");
  const CommandRun c = run({"import", (dir.path() / "euroc").string(), "--out", (dir.path() / "d").string()});
  EXPECT_EQ(c.exit_code, 2) << c.output;
  EXPECT_THAT(c.output, HasSubstr("mav0/controller_1/data.csv: no poses, only a header"));
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "d"));
}

TEST(EurocImport, ADamagedExtrinsicIsNamed) {
  const testing::TempDir dir;
  write_euroc(dir.path() / "euroc", true);
  const auto yaml = dir.path() / "euroc/mav0/cam0/sensor.yaml";
  std::string text = io::read_file(yaml);
  text.replace(text.find("0.999557249008"), 14, "0.5");
  io::write_file_atomically(yaml, text);
  const CommandRun c = run({"import", (dir.path() / "euroc").string(), "--out", (dir.path() / "d").string()});
  EXPECT_EQ(c.exit_code, 2) << c.output;
  EXPECT_THAT(c.output, HasSubstr("cam0/sensor.yaml:8: key 'T_BS' is not a rigid transform"));
}

}  // namespace
}  // namespace camstick
