// SE(3) and SO(3) primitives: the inner loop of every filter and calibration.
#include <benchmark/benchmark.h>

#include <random>

#include "core/geometry/pose_ops.h"
#include "core/geometry/se3.h"
#include "core/geometry/so3.h"

namespace camstick {
namespace {

std::vector<Vector6d> random_twists(size_t n) {
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Vector6d> twists(n);
  for (auto& xi : twists) {
    for (int k = 0; k < 6; ++k) xi[k] = u(rng);
  }
  return twists;
}

void BM_Se3Exp(benchmark::State& state) {
  const auto twists = random_twists(1024);
  size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(se3::exp(twists[i++ & 1023]));
}
BENCHMARK(BM_Se3Exp);

void BM_Se3Log(benchmark::State& state) {
  std::vector<Pose> poses;
  for (const auto& xi : random_twists(1024)) poses.push_back(se3::exp(xi));
  size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(se3::log(poses[i++ & 1023]));
}
BENCHMARK(BM_Se3Log);

void BM_Se3Compose(benchmark::State& state) {
  std::vector<Pose> poses;
  for (const auto& xi : random_twists(1024)) poses.push_back(se3::exp(xi));
  size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(poses[i & 1023] * poses[(i + 1) & 1023]);
    ++i;
  }
}
BENCHMARK(BM_Se3Compose);

void BM_Se3Adjoint(benchmark::State& state) {
  std::vector<Pose> poses;
  for (const auto& xi : random_twists(1024)) poses.push_back(se3::exp(xi));
  size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(se3::adjoint(poses[i++ & 1023]));
}
BENCHMARK(BM_Se3Adjoint);

void BM_So3Log(benchmark::State& state) {
  std::vector<Eigen::Matrix3d> rotations;
  for (const auto& xi : random_twists(1024)) rotations.push_back(so3::exp(xi.tail<3>()));
  size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(so3::log(rotations[i++ & 1023]));
}
BENCHMARK(BM_So3Log);

void BM_InterpolateDecoupled(benchmark::State& state) {
  std::vector<Pose> poses;
  for (const auto& xi : random_twists(1024)) poses.push_back(se3::exp(xi));
  size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(interpolate_decoupled(poses[i & 1023], poses[(i + 1) & 1023], 0.3));
    ++i;
  }
}
BENCHMARK(BM_InterpolateDecoupled);

}  // namespace
}  // namespace camstick
