// A stream prepared once (core/fusion/prepared_stream.h) gives every filter and the
// smoother the same run, bit for bit, as the stream itself: checked on a paper_square
// stream carrying every fault the driver handles (dropout, reordering, repeats, NaN,
// non-unit quaternions, flagged samples, a jump of one controller, a re-localisation, and
// refused samples stamped ahead), so that every rejection reason, re-initialisation and
// confirmation path is exercised. A caller that pushes only part of a prepared stream
// gets the run of that part: where the driver's previous admitted sample is not the one
// the preparation assumed, it computes the continuity itself (taking the prepared one
// there fails the last test: tried).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>

#include "core/fusion/filter_registry.h"
#include "core/fusion/offline_fusion.h"
#include "core/fusion/prepared_stream.h"
#include "core/fusion/streaming_fusion.h"
#include "core/geometry/se3.h"
#include "sim/fault_injection.h"
#include "tests/core/fusion/fusion_test_support.h"

namespace camstick::fusion {
namespace {

std::vector<PoseSample> faulty_stream(const sim::SimulatedDataset& d) {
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
  // Samples the content check refuses, stamped ahead (they carry no time).
  s[s.size() / 3].valid = false;
  s[s.size() / 3].t_s += 1.0;
  s[s.size() * 5 / 8].device = 3;
  s[s.size() * 5 / 8].t_s += 0.04;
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
  FusionOptions options = testing::fusion_options_of(scenario);
  options.controller_noise.correlation_time_s = 0.5;  // for eskf-gm; the other filters ignore it
  // Tracking stamps with the image stamps between them, as E4 asks.
  std::vector<double> queries = testing::stamps_of(d.truth_camera);
  for (const StampedPose& s : d.truth_camera_at_images) queries.push_back(s.t_s);
  std::sort(queries.begin(), queries.end());
  const std::vector<PoseSample> stream = faulty_stream(d);
  const std::vector<ImuSample> imu = d.measured.imu_stream();
  const PreparedStream prepared(stream, d.T_H1_C, d.T_H2_C, options);
  ASSERT_EQ(prepared.samples().size(), stream.size());
  long reinitializations = 0;
  for (const std::string& name : filter_names()) {
    const FusionRun plain = fuse(stream, imu, queries, d.T_H1_C, d.T_H2_C, options, name);
    expect_same_run(plain, fuse(prepared, imu, queries, d.T_H1_C, d.T_H2_C, options, name), name);
    reinitializations += plain.counters.reinitializations;
  }
  EXPECT_GT(reinitializations, 0) << "the re-localisation must restart the filters";
  expect_same_run(smooth(stream, queries, d.T_H1_C, d.T_H2_C, options),
                  smooth(prepared, queries, d.T_H1_C, d.T_H2_C, options), "rts-eskf");
}

// Part of a prepared stream pushed with its entries: a sample of controller 1, 5 cm off,
// is left out. The preparation found the next sample of controller 1 discontinuous with
// it; the driver, whose previous sample of controller 1 is the one before, must find it
// continuous, as the same part pushed without entries does.
TEST(PreparedStream, PartOfAStreamPushedWithItsEntriesRunsAsPushedPlain) {
  const sim::Scenario scenario = testing::paper_square(3.0);
  const sim::SimulatedDataset d = sim::simulate(scenario, 1, sim::ImuStreams::kSkip);
  const FusionOptions options = testing::fusion_options_of(scenario);
  std::vector<PoseSample> stream = d.measured.pose_stream();
  size_t left_out = stream.size() / 2;
  while (stream[left_out].device != 1) ++left_out;
  stream[left_out].T_W_H =
      stream[left_out].T_W_H * se3::from_rt(Eigen::Matrix3d::Identity(), Eigen::Vector3d(0.05, 0.0, 0.0));
  const PreparedStream prepared(stream, d.T_H1_C, d.T_H2_C, options);
  size_t next = left_out + 1;
  while (stream[next].device != 1) ++next;
  ASSERT_FALSE(prepared.samples()[next].continuous) << "the preparation must see the 5 cm";
  StreamingFusion with_entries(make_filter("eskf", options), d.T_H1_C, d.T_H2_C, options);
  StreamingFusion plain(make_filter("eskf", options), d.T_H1_C, d.T_H2_C, options);
  for (size_t k = 0; k < stream.size(); ++k) {
    if (k == left_out) continue;
    const PushResult a = with_entries.push(stream[k], &prepared.samples()[k]);
    const PushResult b = plain.push(stream[k]);
    ASSERT_EQ(a.rejection, b.rejection) << "sample " << k;
    ASSERT_EQ(a.outcome.status, b.outcome.status) << "sample " << k;
    const CameraEstimate x = with_entries.estimate(stream[k].t_s), y = plain.estimate(stream[k].t_s);
    ASSERT_EQ(std::memcmp(x.T_W_C.matrix().data(), y.T_W_C.matrix().data(), 16 * sizeof(double)), 0) << k;
    ASSERT_EQ(std::memcmp(x.covariance.data(), y.covariance.data(), 36 * sizeof(double)), 0) << k;
  }
  EXPECT_EQ(with_entries.counters().rejected, plain.counters().rejected);
  EXPECT_EQ(plain.counters()[Rejection::kDiscontinuous], 0);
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
