#include "sim/fault_injection.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/geometry/se3.h"
#include "core/geometry/so3.h"

namespace camstick::sim {
namespace {

/// Two controllers at 250 Hz for `seconds`, in time order, device 1 first at a stamp.
std::vector<PoseSample> clean_stream(double seconds) {
  std::vector<PoseSample> s;
  for (int k = 0; k < static_cast<int>(seconds * 250); ++k) {
    const double t = k / 250.0;
    for (int device = 1; device <= 2; ++device) {
      const Pose T = se3::from_rt(so3::exp(Eigen::Vector3d(0.1 * t, 0.2, device)), Eigen::Vector3d(t, device, 0.0));
      s.push_back({t, device, T, std::nullopt, true});
    }
  }
  return s;
}

long count_if(const std::vector<PoseSample>& s, const std::function<bool(size_t)>& f) {
  long n = 0;
  for (size_t i = 0; i < s.size(); ++i) n += f(i);
  return n;
}

TEST(FaultInjection, DropoutRemovesExactlyTheWindowOfTheDevice) {
  std::vector<PoseSample> s = clean_stream(4.0);
  EXPECT_EQ(inject_dropout(s, 2, 1.0, 2.0), 250);
  EXPECT_EQ(s.size(), 2000u - 250u);
  EXPECT_EQ(count_if(s, [&](size_t i) { return s[i].device == 2 && s[i].t_s >= 1.0 && s[i].t_s < 2.0; }), 0);
  EXPECT_EQ(inject_dropout(s, 0, 3.0, 10.0), 500);
}

// Every swap delays one sample behind a later one, and swaps never chain: the number of
// samples stamped earlier than some sample before them equals the swap count.
TEST(FaultInjection, ReorderingDelaysExactlyOneSamplePerSwap) {
  std::vector<PoseSample> s = clean_stream(20.0);
  const long swaps = inject_reordering(s, 0, 0.02, 3);
  // 10^4 samples, 2 % per eligible position: about 100.
  EXPECT_GT(swaps, 50);
  EXPECT_LT(swaps, 200);
  double newest = -1.0;
  long late = 0;
  for (const PoseSample& x : s) {
    if (x.t_s < newest) ++late;
    newest = std::max(newest, x.t_s);
  }
  EXPECT_EQ(late, swaps);
}

TEST(FaultInjection, RepeatsNansQuaternionsAndFlagsChangeTheCountedSamples) {
  const std::vector<PoseSample> clean = clean_stream(10.0);
  std::vector<PoseSample> s = clean;
  const long repeats = inject_repeats(s, 1, 0.05, 1);
  EXPECT_EQ(static_cast<long>(s.size()) - static_cast<long>(clean.size()), repeats);
  EXPECT_EQ(count_if(s, [&](size_t i) { return i > 0 && s[i].t_s == s[i - 1].t_s && s[i].device == s[i - 1].device; }),
            repeats);
  s = clean;
  const long nans = inject_nans(s, 0, 0.05, 1);
  EXPECT_EQ(count_if(s, [&](size_t i) { return !s[i].T_W_H.matrix().allFinite(); }), nans);
  s = clean;
  const long quaternions = inject_non_unit_quaternions(s, 2, 0.05, 1.1, 1);
  EXPECT_EQ(count_if(s,
                     [&](size_t i) {
                       const Eigen::Matrix3d R = s[i].T_W_H.linear();
                       return (R.transpose() * R - Eigen::Matrix3d::Identity()).norm() > 1e-3;
                     }),
            quaternions);
  EXPECT_EQ(count_if(s, [&](size_t i) { return s[i].device == 1 && s[i].T_W_H.matrix() != clean[i].T_W_H.matrix(); }),
            0);
  s = clean;
  const long flags = inject_invalid_flags(s, 0, 0.05, 1);
  EXPECT_EQ(count_if(s, [&](size_t i) { return !s[i].valid; }), flags);
  // 5 % of 5000 (device 2) or 10^4 samples: far from none.
  EXPECT_GT(std::min({repeats, nans, quaternions, flags}), 100);
}

TEST(FaultInjection, SameSeedSameFaultsOtherSeedOtherFaults) {
  std::vector<PoseSample> a = clean_stream(5.0), b = clean_stream(5.0), c = clean_stream(5.0);
  inject_invalid_flags(a, 0, 0.1, 42);
  inject_invalid_flags(b, 0, 0.1, 42);
  inject_invalid_flags(c, 0, 0.1, 43);
  long same = 0, differ = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    same += a[i].valid == b[i].valid;
    differ += a[i].valid != c[i].valid;
  }
  EXPECT_EQ(same, static_cast<long>(a.size()));
  EXPECT_GT(differ, 0);
}

TEST(FaultInjection, JumpsMoveTheWindowByTheBodyOrTheWorldOffset) {
  const std::vector<PoseSample> clean = clean_stream(3.0);
  std::vector<PoseSample> s = clean;
  const Pose J = se3::from_rt(so3::exp(Eigen::Vector3d(0.0, 0.0, 0.02)), Eigen::Vector3d(0.01, 0.0, 0.0));
  EXPECT_EQ(inject_jump(s, 1, 1.0, 1.5, J), 125);
  for (size_t i = 0; i < s.size(); ++i) {
    const bool in = s[i].device == 1 && s[i].t_s >= 1.0 && s[i].t_s < 1.5;
    const Pose expected = in ? Pose(clean[i].T_W_H * J) : clean[i].T_W_H;
    EXPECT_LT((s[i].T_W_H.matrix() - expected.matrix()).cwiseAbs().maxCoeff(), 1e-15) << i;
  }
  s = clean;
  EXPECT_EQ(inject_world_jump(s, 0, 2.0, 1e9, J), 500);
  EXPECT_LT((s.back().T_W_H.matrix() - (J * clean.back().T_W_H).matrix()).cwiseAbs().maxCoeff(), 1e-15);
}

}  // namespace
}  // namespace camstick::sim
