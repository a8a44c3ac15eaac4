// The lighthouse pose solver against the truth: exact recovery without noise (both
// stations and one), and a covariance whose NEES follows chi-square(6) over many draws.
#include "sim/lighthouse/pose_solver.h"

#include <gtest/gtest.h>

#include "core/fusion/chi_square.h"
#include "core/geometry/se3.h"
#include "sim/random_streams.h"

namespace camstick::sim::lighthouse {
namespace {

Pose at(const Eigen::Vector3d& p, const Eigen::Vector3d& rpy_rad = Eigen::Vector3d::Zero()) {
  const Eigen::Matrix3d R = (Eigen::AngleAxisd(rpy_rad.z(), Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(rpy_rad.y(), Eigen::Vector3d::UnitY()) *
                             Eigen::AngleAxisd(rpy_rad.x(), Eigen::Vector3d::UnitX()))
                                .toRotationMatrix();
  return se3::from_rt(R, p);
}

struct SolverSetup {
  world::Scene scene{world::default_world(), {}, at({-1.5, -1.5, -3.0})};
  Constellation constellation = vive_controller_constellation();
  Pose T_W_H = at({0.2, 0.1, 1.35}, {0.1, -0.15, 0.7});
  SolverSetup() { scene.set_stick_pose(at({3.0, 3.0, 5.0})); }  // the stick's own bodies away from the rays

  std::vector<SweepHit> hits(const SweepOptions& options, std::mt19937_64& rng, int only_station = -1) const {
    std::vector<SweepHit> out;
    for (int s = 0; s < static_cast<int>(scene.config().base_stations.size()); ++s) {
      if (only_station >= 0 && s != only_station) continue;
      for (int axis = 0; axis < 2; ++axis) sweep(scene, s, axis, 0.0, T_W_H, 1, constellation, options, rng, out);
    }
    return out;
  }
};

double pose_error(const Pose& a, const Pose& b) { return se3::log(a.inverse() * b).norm(); }

TEST(PoseSolver, RecoversANoiseFreePoseTo1e9FromBothStationsAndFromOne) {
  SolverSetup setup;
  SweepOptions options;
  options.timing_jitter_s = 0.0;
  std::mt19937_64 rng(3);
  Vector6d offset;
  offset << 0.02, -0.015, 0.01, 0.03, -0.04, 0.05;  // 2.7 cm, 3.8 deg from the truth
  for (const int station : {-1, 0, 1}) {
    const std::vector<SweepHit> hits = setup.hits(options, rng, station);
    ASSERT_GE(hits.size(), 8u) << station;
    const SolveResult r = solve_pose(hits, setup.constellation, setup.scene.config().base_stations,
                                     setup.T_W_H * se3::exp(offset), SweepOptions{}.angle_sigma_rad());
    ASSERT_TRUE(r.solution) << to_string(r.failure);
    EXPECT_LT((r.solution->T_W_H.translation() - setup.T_W_H.translation()).norm(), 1e-9) << station;
    EXPECT_LT(pose_error(r.solution->T_W_H, setup.T_W_H), 1e-9) << station;
    EXPECT_EQ(r.solution->stations, station < 0 ? 2 : 1);
  }
}

TEST(PoseSolver, CovariancePassesAChiSquareCheckOverManyDraws) {
  SolverSetup setup;
  SweepOptions options;  // the default 250 ns jitter
  std::mt19937_64 rng(11);
  const int draws = 400;
  double nees_sum = 0.0;
  int inside_95 = 0;
  const double q95 = fusion::chi_square_quantile(0.95, 6);
  for (int k = 0; k < draws; ++k) {
    const std::vector<SweepHit> hits = setup.hits(options, rng);
    const SolveResult r = solve_pose(hits, setup.constellation, setup.scene.config().base_stations, setup.T_W_H,
                                     options.angle_sigma_rad());
    ASSERT_TRUE(r.solution) << to_string(r.failure);
    // T_W_H_true = T_W_H_est exp(xi): the solver's covariance is that of xi.
    const Vector6d xi = se3::log(r.solution->T_W_H.inverse() * setup.T_W_H);
    const double nees = xi.dot(r.solution->covariance.ldlt().solve(xi));
    nees_sum += nees;
    inside_95 += nees <= q95;
  }
  // The mean of `draws` chi-square(6) values has std sqrt(12 / draws); 3.3 sigma bounds
  // (two-sided 0.1 %). The fraction inside the 95 % quantile: binomial, 3.3 sigma.
  const double mean = nees_sum / draws;
  EXPECT_NEAR(mean, 6.0, 3.3 * std::sqrt(12.0 / draws));
  EXPECT_NEAR(inside_95 / static_cast<double>(draws), 0.95, 3.3 * std::sqrt(0.95 * 0.05 / draws));
}

TEST(PoseSolver, FewerThanFourDiodesGiveNoPose) {
  SolverSetup setup;
  SweepOptions options;
  std::mt19937_64 rng(5);
  std::vector<SweepHit> hits = setup.hits(options, rng);
  std::vector<SweepHit> three;
  for (const SweepHit& h : hits) {
    if (h.diode == hits[0].diode || h.diode == hits[1].diode || h.diode == hits[2].diode) three.push_back(h);
  }
  const SolveResult r = solve_pose(three, setup.constellation, setup.scene.config().base_stations, setup.T_W_H,
                                   options.angle_sigma_rad());
  EXPECT_FALSE(r.solution);
  EXPECT_EQ(r.failure, SolveFailure::kTooFewDiodes);
}

}  // namespace
}  // namespace camstick::sim::lighthouse
