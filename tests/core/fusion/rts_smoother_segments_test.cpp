// The smoother in segments (FusionOptions::smoother_segment_stamps, smoother_pass.h): it
// runs the forward pass again from a checkpoint per segment and must answer as the
// smoother that keeps every node in memory, bit for bit, over each smoothable filter, on
// streams with faults (a re-initialisation, a dropout, repeated, reordered and NaN
// samples) and with segment boundaries at every node.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>

#include "core/errors.h"
#include "core/fusion/filter_registry.h"
#include "core/fusion/fusion_yaml.h"
#include "core/fusion/rts_smoother.h"
#include "core/geometry/se3.h"
#include "sim/fault_injection.h"
#include "tests/core/fusion/fusion_test_support.h"

namespace camstick::fusion {
namespace {

/// vive_real_square.yaml shortened: a tracker error correlated in time, as the -gm filters need.
sim::Scenario vive_real(double duration_s) {
  sim::Scenario s = sim::load_scenario(std::string(CAMSTICK_SOURCE_DIR) + "/scenarios/vive_real_square.yaml");
  for (double& d : s.durations_s) d = std::min(d, duration_s);
  return s;
}

struct Recording {
  sim::SimulatedDataset dataset;
  FusionOptions options;
  std::vector<PoseSample> stream;
  std::vector<double> queries;
};

/// `duration_s` of both controllers (and their IMUs) with faults: the world frame moves by
/// 5 cm at 40 % of the run for good (every sample gated for reinitialize_after_s, then a
/// restart), controller 2 drops out for 0.5 s, and a few samples come twice, out of order
/// or with a NaN. Queries at the camera's stamps, at some tracking stamps, and two at one time.
Recording recording(const std::string& filter, double duration_s) {
  const sim::Scenario scenario =
      models_correlated_error(filter) ? vive_real(duration_s) : testing::paper_square(duration_s);
  Recording r{sim::simulate(scenario, 1), scenario.fusion_options, {}, {}};
  r.stream = r.dataset.measured.pose_stream();
  const Pose jump = se3::from_rt(Eigen::Matrix3d::Identity(), Eigen::Vector3d(0.05, 0.0, 0.0));
  sim::inject_world_jump(r.stream, 0, 0.4 * duration_s, 1e9, jump);
  sim::inject_dropout(r.stream, 2, 0.7 * duration_s, 0.7 * duration_s + 0.5);
  sim::inject_repeats(r.stream, 1, 0.002, 3);
  sim::inject_reordering(r.stream, 2, 0.002, 4);
  sim::inject_nans(r.stream, 1, 0.002, 5);
  r.queries = testing::stamps_of(r.dataset.truth_camera);
  for (size_t k = 0; k < r.stream.size(); k += 97) r.queries.push_back(r.stream[k].t_s);
  r.queries.push_back(0.5 * duration_s);
  r.queries.push_back(0.5 * duration_s);
  std::sort(r.queries.begin(), r.queries.end());
  return r;
}

FusionRun smoothed(const Recording& r, const std::string& filter, long segment_stamps) {
  FusionOptions o = r.options;
  o.smoother_segment_stamps = segment_stamps;
  return smooth(r.stream, r.dataset.measured.imu_stream(), r.queries, r.dataset.T_H1_C, r.dataset.T_H2_C, o, filter);
}

constexpr long kEveryNode = 1000000000;  ///< one segment: every node in memory

/// Largest difference of the positions (m), the orientations (rad: |R_a - R_b|_F / sqrt(2),
/// 2 sin of half the angle between them) and the covariances (m^2, rad^2, entry by entry);
/// validity, status and counters equal.
struct Difference {
  double position = 0.0, rotation = 0.0, covariance = 0.0;
  bool bit_identical = true;
};

Difference compare(const FusionRun& in_memory, const FusionRun& segmented, const std::string& what) {
  Difference d;
  EXPECT_EQ(segmented.filter, in_memory.filter) << what;
  EXPECT_EQ(segmented.imu_received, in_memory.imu_received) << what;
  EXPECT_EQ(segmented.imu_not_used, in_memory.imu_not_used) << what;
  const FusionCounters &a = in_memory.counters, &b = segmented.counters;
  EXPECT_EQ(a.received, b.received) << what;
  EXPECT_EQ(a.accepted, b.accepted) << what;
  EXPECT_EQ(a.not_used, b.not_used) << what;
  EXPECT_EQ(a.reinitializations, b.reinitializations) << what;
  EXPECT_EQ(a.divergences, b.divergences) << what;
  EXPECT_EQ(a.driver_gated_checks, b.driver_gated_checks) << what;
  EXPECT_EQ(a.received_by_device, b.received_by_device) << what;
  EXPECT_EQ(a.accepted_by_device, b.accepted_by_device) << what;
  EXPECT_EQ(a.rejected, b.rejected) << what;
  EXPECT_EQ(in_memory.estimates.size(), segmented.estimates.size()) << what;
  for (size_t i = 0; i < std::min(in_memory.estimates.size(), segmented.estimates.size()); ++i) {
    const CameraEstimate &x = in_memory.estimates[i], &y = segmented.estimates[i];
    EXPECT_EQ(x.t_s, y.t_s) << what;
    EXPECT_EQ(x.valid, y.valid) << what << " at " << x.t_s;
    EXPECT_EQ(x.status, y.status) << what << " at " << x.t_s;
    d.position = std::max(d.position, (x.T_W_C.translation() - y.T_W_C.translation()).norm());
    d.rotation = std::max(d.rotation, (x.T_W_C.linear() - y.T_W_C.linear()).norm() / std::sqrt(2.0));
    d.covariance = std::max(d.covariance, (x.covariance - y.covariance).cwiseAbs().maxCoeff());
    d.bit_identical = d.bit_identical &&
                      std::memcmp(x.T_W_C.matrix().data(), y.T_W_C.matrix().data(), 16 * sizeof(double)) == 0 &&
                      std::memcmp(x.covariance.data(), y.covariance.data(), 36 * sizeof(double)) == 0;
  }
  return d;
}

/// The smoother in segments of `segment_stamps` against the one in memory.
void expect_same_answers(const std::string& filter, double duration_s, long segment_stamps) {
  const Recording r = recording(filter, duration_s);
  const FusionRun in_memory = smoothed(r, filter, kEveryNode);
  const FusionRun segmented = smoothed(r, filter, segment_stamps);
  const std::string what = filter + ", segments of " + std::to_string(segment_stamps);
  EXPECT_EQ(in_memory.smoother_segments, 1) << what;
  EXPECT_GE(in_memory.counters.reinitializations, 1) << what;  // a segment starts at a restart
  long valid = 0;
  for (const CameraEstimate& e : in_memory.estimates) valid += e.valid;
  EXPECT_GT(valid, static_cast<long>(in_memory.estimates.size()) * 9 / 10) << what;
  const Difference d = compare(in_memory, segmented, what);
  std::printf("%s: %ld segments, %ld estimates; largest difference: %.3g m, %.3g rad, covariance %.3g; %s\n",
              what.c_str(), segmented.smoother_segments, static_cast<long>(segmented.estimates.size()), d.position,
              d.rotation, d.covariance, d.bit_identical ? "bit-identical" : "NOT bit-identical");
  // The requirement is 1e-9 m / rad; the second forward pass performs the same operations
  // from the same state, so nothing differs at all.
  EXPECT_LE(d.position, 1e-9) << what;
  EXPECT_LE(d.rotation, 1e-9) << what;
  EXPECT_LE(d.covariance, 1e-15) << what;
  EXPECT_TRUE(d.bit_identical) << what;
}

// 20 s at 250 Hz: about 5100 distinct stamps, eleven segments of 500.
TEST(RtsSmootherSegments, AnswerAsTheSmootherWithEveryNodeInMemoryOverEachFilter) {
  for (const std::string& filter : smoothable_filters()) expect_same_answers(filter, 20.0, 500);
}

// A segment of one node: a segment boundary before every node, among them the one the
// re-initialisation starts (at the stamp of the outlier before it) and those of the
// queries between and at tracking stamps.
TEST(RtsSmootherSegments, AnswerTheSameWithABoundaryAtEveryNode) {
  expect_same_answers("eskf", 4.0, 1);
  expect_same_answers("imu-eskf-gm", 4.0, 1);
  expect_same_answers("eskf-gm", 4.0, 7);
}

TEST(RtsSmootherSegments, KeepTheMemoryOfASegmentAndItsCheckpoints) {
  const Recording r = recording("eskf", 20.0);
  const FusionRun in_memory = smoothed(r, "eskf", kEveryNode);
  const FusionRun segmented = smoothed(r, "eskf", 500);
  const FusionRun automatic = smoothed(r, "eskf", 0);  // the square root of the stamps: about 72
  std::printf(
      "peak memory of nodes and checkpoints: %ld B in memory, %ld B in %ld segments of 500, %ld B in %ld "
      "segments (automatic)\n",
      in_memory.smoother_peak_bytes, segmented.smoother_peak_bytes, segmented.smoother_segments,
      automatic.smoother_peak_bytes, automatic.smoother_segments);
  EXPECT_GE(segmented.smoother_segments, 10);
  EXPECT_LT(segmented.smoother_peak_bytes * 3, in_memory.smoother_peak_bytes);
  EXPECT_LT(automatic.smoother_peak_bytes * 10, in_memory.smoother_peak_bytes);
  EXPECT_TRUE(compare(in_memory, automatic, "automatic").bit_identical);
}

TEST(RtsSmootherSegments, TheSegmentLengthIsAFusionOption) {
  const FusionOptions read =
      read_fusion_options(YAML::Load("smoother_segment_stamps: 500\ntimeout_s: 0.1"), "fusion.yaml");
  EXPECT_EQ(read.smoother_segment_stamps, 500);
  EXPECT_EQ(FusionOptions().smoother_segment_stamps, 0);  // the square root of the stamps
  EXPECT_EQ(read_fusion_options(fusion_options_yaml(read), "fusion.yaml").smoother_segment_stamps, 500);
}

TEST(RtsSmootherSegments, ANegativeSegmentLengthIsRefused) {
  FusionOptions o;
  o.smoother_segment_stamps = -1;
  try {
    o.validate();
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("smoother_segment_stamps"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace camstick::fusion
