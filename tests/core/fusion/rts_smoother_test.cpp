#include "core/fusion/rts_smoother.h"

#include <gtest/gtest.h>

#include <Eigen/QR>
#include <random>

#include "core/fusion/consistency.h"
#include "core/geometry/se3.h"
#include "core/geometry/so3.h"
#include "sim/fault_injection.h"
#include "tests/core/fusion/fusion_test_support.h"

namespace camstick::fusion {
namespace {

// Without process noise the smoother is the batch least-squares fit of the motion model
// to all measurements: here a camera (X = I, so the position and orientation noise are
// independent) on a parabola p0 + v0 t + a0 t^2 / 2 at a fixed orientation, noise
// isotropic: per axis an ordinary least-squares quadratic. The prior on the motion
// (sigma 0.5 m/s, 1 m/s^2) weighs 1e-9 of the data's information, so the two agree to
// far below the estimate's 2e-5 m standard error: 1e-8 m.
TEST(RtsSmoother, WithoutProcessNoiseItIsTheBatchLeastSquaresFit) {
  FusionOptions o;
  o.single_device = true;  // one controller only: nothing else can confirm the start
  o.eskf.jerk_psd_m2_s5 = 1e-30;
  o.eskf.angular_acceleration_psd_rad2_s3 = 1e-30;
  const Eigen::Matrix3d R = so3::exp(Eigen::Vector3d(0.3, -0.4, 0.5));
  const Eigen::Vector3d p0(0.5, -0.2, 1.0), v0(0.05, 0.02, -0.03), a0(0.004, -0.002, 0.001);
  std::mt19937_64 rng(17);
  std::normal_distribution<double> n(0.0, 1.0);
  std::vector<PoseSample> stream;
  constexpr int kN = 2500;
  for (int k = 0; k < kN; ++k) {
    const double t = 0.004 * k;
    const Pose truth = se3::from_rt(R, p0 + v0 * t + 0.5 * a0 * t * t);
    Vector6d xi;
    for (int i = 0; i < 3; ++i) xi[i] = o.controller_noise.translation_sigma_m * n(rng);
    for (int i = 3; i < 6; ++i) xi[i] = o.controller_noise.rotation_sigma_rad * n(rng);
    stream.push_back({t, 1, truth * se3::exp(xi), std::nullopt, true});
  }
  std::vector<double> queries;
  for (int k = 0; k < kN; k += 250) queries.push_back(0.004 * k);
  const FusionRun r = smooth(stream, queries, Pose::Identity(), Pose::Identity(), o);
  Eigen::MatrixXd A(kN, 3);
  Eigen::MatrixXd b(kN, 3);
  for (int k = 0; k < kN; ++k) {
    const double t = stream[k].t_s;
    A.row(k) << 1.0, t, 0.5 * t * t;
    b.row(k) = stream[k].T_W_H.translation().transpose();
  }
  const Eigen::MatrixXd coefficients = A.colPivHouseholderQr().solve(b);
  for (size_t q = 0; q < queries.size(); ++q) {
    const double t = queries[q];
    const Eigen::Vector3d fit = (Eigen::RowVector3d(1.0, t, 0.5 * t * t) * coefficients).transpose();
    EXPECT_LT((r.estimates[q].T_W_C.translation() - fit).norm(), 1e-8) << t;
  }
}

// Inside a gap the smoother bridges from both sides, so its covariance peaks in the
// middle (equal information on both sides); the estimate is flagged invalid where no
// accepted measurement lies within the timeout on either side.
TEST(RtsSmoother, BridgesAGapFromBothSidesAndFlagsItsMiddle) {
  const sim::Scenario scenario = testing::paper_square(12.0);
  const sim::SimulatedDataset d = sim::simulate(scenario, 1);
  const FusionOptions o = testing::fusion_options_of(scenario);
  std::vector<PoseSample> s = d.measured.pose_stream();
  sim::inject_dropout(s, 0, 6.0, 6.5);
  std::vector<double> queries;
  for (int k = 0; k <= 70; ++k) queries.push_back(5.9 + 0.01 * k);
  const FusionRun r = smooth(s, queries, d.T_H1_C, d.T_H2_C, o);
  const double last = 6.0 - 0.004, first = 6.5;
  double peak = 0.0, peak_t = 0.0;
  for (const CameraEstimate& e : r.estimates) {
    const bool near_data = std::min(std::abs(e.t_s - last), std::abs(first - e.t_s)) <= o.timeout_s ||
                           e.t_s <= last || e.t_s >= first;
    EXPECT_EQ(e.valid, near_data) << e.t_s;
    const double trace = e.covariance.topLeftCorner<3, 3>().trace();
    if (trace > peak) peak = trace, peak_t = e.t_s;
  }
  EXPECT_NEAR(peak_t, 0.5 * (last + first), 0.02);
}

}  // namespace
}  // namespace camstick::fusion
