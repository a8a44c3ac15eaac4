// A stream prepared once (core/fusion/prepared_stream.h) gives every filter and the
// smoother the same run, bit for bit, as the stream itself: checked on a paper_square
// stream carrying every fault the driver handles (dropout, reordering, repeats, NaN,
// non-unit quaternions, flagged samples, a jump of one controller, a re-localisation), so
// that every rejection reason, re-initialisation and confirmation path is exercised, and
// with refused samples stamped ahead, after which the smoother's previous admitted sample
// is not the stream's (a driver that took the prepared continuity there fails it: tried).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>

#include "core/fusion/filter_registry.h"
#include "core/fusion/offline_fusion.h"
#include "core/fusion/prepared_stream.h"
#include "core/geometry/se3.h"
#include "sim/fault_injection.h"
#include "tests/core/fusion/fusion_test_support.h"

namespace camstick::fusion {
namespace {

std::vector<PoseSample> faulty_stream(const sim::SimulatedDataset& d, const std::vector<double>& queries) {
  std::vector<PoseSample> s = d.measured.pose_stream();
  sim::inject_dropout(s, 2, 3.0, 4.5);
  sim::inject_reordering(s, 0, 0.01, 11);
  sim::inject_repeats(s, 0, 0.01, 12);
  sim::inject_nans(s, 1, 0.01, 13);
  sim::inject_non_unit_quaternions(s, 2, 0.01, 1.05, 14);
  sim::inject_invalid_flags(s, 0, 0.01, 15);
  Vector6d jump;
  jump << 0.02, 0.0, 0.0, 0.0, 0.0, M_PI / 180.0;
  sim::inject_jump(s, 1, 6.0, 6.5, se3::exp(jump));
  sim::inject_world_jump(s, 0, 9.0, 1e9, se3::from_rt(Eigen::Matrix3d::Identity(), Eigen::Vector3d(0.05, 0.0, 0.0)));
  // Samples the content check refuses, stamped 1 s ahead: the smoother answers the queries
  // before them and so moves its order check past samples the stream's own check admits.
  s[s.size() / 3].valid = false;
  s[s.size() / 3].t_s += 1.0;
  // 40 ms ahead, within the timeout (0.1 s), so that the next admitted sample is not a
  // resumption, whose confirmation would hide its continuity.
  const size_t ahead = s.size() * 5 / 8;  // at about 7.5 s, clear of the other faults
  s[ahead].device = 3;
  s[ahead].t_s += 0.04;
  // The smoother answers the queries before it and refuses the samples stamped before the
  // last of them. The last such sample of controller 1, 5 cm off: continuity against it
  // (the stream's previous sample) refuses the next one, continuity against the
  // smoother's own previous (40 ms older) does not.
  const double answered_s = *(std::lower_bound(queries.begin(), queries.end(), s[ahead].t_s) - 1);
  size_t last = ahead;
  for (size_t k = ahead + 1; k < s.size() && s[k].t_s < s[ahead].t_s; ++k) {
    if (s[k].device == 1 && s[k].t_s < answered_s) last = k;
  }
  s[last].T_W_H = s[last].T_W_H * se3::from_rt(Eigen::Matrix3d::Identity(), Eigen::Vector3d(0.05, 0.0, 0.0));
  return s;
}

/// Every number of the two runs, compared as bits.
void expect_same_run(const FusionRun& a, const FusionRun& b, const std::string& name) {
  ASSERT_EQ(a.estimates.size(), b.estimates.size()) << name;
  for (size_t i = 0; i < a.estimates.size(); ++i) {
    const CameraEstimate &x = a.estimates[i], &y = b.estimates[i];
    ASSERT_EQ(x.valid, y.valid) << name << " at " << x.t_s;
    ASSERT_EQ(x.status, y.status) << name << " at " << x.t_s;
    ASSERT_EQ(std::memcmp(x.T_W_C.matrix().data(), y.T_W_C.matrix().data(), 16 * sizeof(double)), 0)
        << name << " at " << x.t_s;
    ASSERT_EQ(std::memcmp(x.covariance.data(), y.covariance.data(), 36 * sizeof(double)), 0) << name << " at " << x.t_s;
  }
  const FusionCounters &p = a.counters, &q = b.counters;
  EXPECT_EQ(p.rejected, q.rejected) << name;
  EXPECT_EQ(p.received, q.received) << name;
  EXPECT_EQ(p.accepted, q.accepted) << name;
  EXPECT_EQ(p.not_used, q.not_used) << name;
  EXPECT_EQ(p.reinitializations, q.reinitializations) << name;
  EXPECT_EQ(p.divergences, q.divergences) << name;
  EXPECT_EQ(p.driver_gated_checks, q.driver_gated_checks) << name;
  EXPECT_EQ(p.received_by_device, q.received_by_device) << name;
  EXPECT_EQ(p.accepted_by_device, q.accepted_by_device) << name;
  EXPECT_EQ(a.imu_received, b.imu_received) << name;
  EXPECT_EQ(a.imu_not_used, b.imu_not_used) << name;
}

TEST(PreparedStream, EveryFilterAndTheSmootherRunAsOnTheStreamItself) {
  const sim::Scenario scenario = testing::paper_square(12.0);
  const sim::SimulatedDataset d = sim::simulate(scenario, 1);
  const FusionOptions options = testing::fusion_options_of(scenario);
  // Tracking stamps with the image stamps between them, as E4 asks.
  std::vector<double> queries = testing::stamps_of(d.truth_camera);
  for (const StampedPose& s : d.truth_camera_at_images) queries.push_back(s.t_s);
  std::sort(queries.begin(), queries.end());
  const std::vector<PoseSample> stream = faulty_stream(d, queries);
  const std::vector<ImuSample> imu = d.measured.imu_stream();
  const PreparedStream prepared(stream, d.T_H1_C, d.T_H2_C, options);
  ASSERT_EQ(prepared.samples().size(), stream.size());
  long reinitializations = 0, fuse_out_of_order = 0;
  for (const std::string& name : filter_names()) {
    const FusionRun plain = fuse(stream, imu, queries, d.T_H1_C, d.T_H2_C, options, name);
    expect_same_run(plain, fuse(prepared, imu, queries, d.T_H1_C, d.T_H2_C, options, name), name);
    reinitializations += plain.counters.reinitializations;
    fuse_out_of_order = plain.counters[Rejection::kOutOfOrder];  // the stream's own refusals
  }
  EXPECT_GT(reinitializations, 0) << "the re-localisation must restart the filters";
  const FusionRun smoothed = smooth(stream, queries, d.T_H1_C, d.T_H2_C, options);
  // The samples stamped ahead leave the smoother's order check ahead of the stream's: the
  // case where the driver's previous admitted sample is not the prepared one.
  EXPECT_GT(smoothed.counters[Rejection::kOutOfOrder], fuse_out_of_order) << "no such case";
  expect_same_run(smoothed, smooth(prepared, queries, d.T_H1_C, d.T_H2_C, options), "rts-eskf");
}

TEST(PreparedStream, RefusesOptionsOrTransformsItWasNotMadeFor) {
  const sim::Scenario scenario = testing::paper_square(2.0);
  const sim::SimulatedDataset d = sim::simulate(scenario, 1, sim::ImuStreams::kSkip);
  const FusionOptions options = testing::fusion_options_of(scenario);
  const std::vector<PoseSample> stream = d.measured.pose_stream();
  const std::vector<double> queries = testing::stamps_of(d.truth_camera);
  const PreparedStream prepared(stream, d.T_H1_C, d.T_H2_C, options);
  // The process noise is the filter's: the same preparation serves it.
  FusionOptions other_process_noise = options;
  other_process_noise.eskf.jerk_psd_m2_s5 *= 10.0;
  EXPECT_NO_THROW(fuse(prepared, {}, queries, d.T_H1_C, d.T_H2_C, other_process_noise, "eskf"));
  FusionOptions other_noise = options;
  other_noise.controller_noise.translation_sigma_m *= 2.0;
  EXPECT_THROW(fuse(prepared, {}, queries, d.T_H1_C, d.T_H2_C, other_noise, "eskf"), std::invalid_argument);
  FusionOptions other_speed = options;
  other_speed.max_speed_m_s *= 2.0;
  EXPECT_THROW(smooth(prepared, queries, d.T_H1_C, d.T_H2_C, other_speed), std::invalid_argument);
  FusionOptions other_gate = options;
  other_gate.eskf.gate_probability = 0.99;
  EXPECT_THROW(fuse(prepared, {}, queries, d.T_H1_C, d.T_H2_C, other_gate, "eskf"), std::invalid_argument);
  const Pose moved = d.T_H1_C * se3::from_rt(Eigen::Matrix3d::Identity(), Eigen::Vector3d(1e-3, 0.0, 0.0));
  EXPECT_THROW(fuse(prepared, {}, queries, moved, d.T_H2_C, options, "eskf"), std::invalid_argument);
}

}  // namespace
}  // namespace camstick::fusion
