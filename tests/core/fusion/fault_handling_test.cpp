// Each fault a live filter meets, injected by the simulator (sim/fault_injection.h) into
// the paper scenario's stream: the fusion counts it by reason and keeps a valid,
// consistent output, or flags the output invalid; it never makes one up.
#include <gtest/gtest.h>

#include "core/fusion/consistency.h"
#include "core/fusion/filter_registry.h"
#include "core/fusion/offline_fusion.h"
#include "core/fusion/streaming_fusion.h"
#include "core/geometry/se3.h"
#include "sim/fault_injection.h"
#include "tests/core/fusion/fusion_test_support.h"

namespace camstick::fusion {
namespace {

// A consistent filter's NEES is chi-square(6): a single estimate exceeds the 1 - 1e-6
// quantile (39.0) with probability 1e-6, so over the ~2500 samples of a window a
// consistent filter passes with probability > 0.997.
const double kNeesMax = chi_square_quantile(1.0 - 1e-6, 6.0);

class FaultHandling : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    scenario_ = new sim::Scenario(testing::paper_square(20.0));
    dataset_ = new sim::SimulatedDataset(sim::simulate(*scenario_, 1));
  }
  static void TearDownTestSuite() {
    delete dataset_;
    delete scenario_;
  }
  const sim::SimulatedDataset& d() const { return *dataset_; }
  FusionOptions options() const { return testing::fusion_options_of(*scenario_); }
  std::vector<PoseSample> stream() const { return d().measured.pose_stream(); }
  FusionRun run(const std::vector<PoseSample>& s, const std::string& filter = "eskf") const {
    return fuse(s, testing::stamps_of(d().truth_camera), d().T_H1_C, d().T_H2_C, options(), filter);
  }
  /// Largest NEES of the valid estimates stamped in [t0, t1).
  double max_nees(const FusionRun& r, double t0, double t1) const {
    double worst = 0.0;
    for (size_t i = 0; i < r.estimates.size(); ++i) {
      const CameraEstimate& e = r.estimates[i];
      if (e.valid && e.t_s >= t0 && e.t_s < t1) worst = std::max(worst, pose_nees(e, d().truth_camera[i].pose));
    }
    return worst;
  }

  static sim::Scenario* scenario_;
  static sim::SimulatedDataset* dataset_;
};
sim::Scenario* FaultHandling::scenario_ = nullptr;
sim::SimulatedDataset* FaultHandling::dataset_ = nullptr;

TEST_F(FaultHandling, OneControllerDropsOutAndTheOtherCarriesOn) {
  std::vector<PoseSample> s = stream();
  const long removed = sim::inject_dropout(s, 2, 8.0, 13.0);
  EXPECT_EQ(removed, 1250);  // 5 s at 250 Hz
  const FusionRun r = run(s);
  EXPECT_EQ(r.counters.received, static_cast<long>(s.size()));
  // The first sample waits for the other controller's agreement (issue 12: no start from
  // one controller alone), so at most one start-up sample is unconfirmed.
  EXPECT_LE(r.counters[Rejection::kUnconfirmed], 1);
  EXPECT_EQ(r.counters.total_rejected() - r.counters[Rejection::kOutlier] - r.counters[Rejection::kUnconfirmed], 0);
  for (const CameraEstimate& e : r.estimates) ASSERT_TRUE(e.valid) << e.t_s;
  EXPECT_LT(max_nees(r, 8.0, 13.0), kNeesMax);
  // With one controller the steady-state covariance is larger than with two.
  const auto trace_at = [&](double t) {
    const size_t i = static_cast<size_t>(std::lround(t * scenario_->rates.tracking_hz));
    return r.estimates[i].covariance.topLeftCorner<3, 3>().trace();
  };
  EXPECT_GT(trace_at(12.9), 1.2 * trace_at(7.9));
  EXPECT_LT(trace_at(18.0), trace_at(12.9));
}

TEST_F(FaultHandling, BothDropOutCovarianceGrowsThenTheOutputIsFlaggedInvalid) {
  std::vector<PoseSample> s = stream();
  EXPECT_EQ(sim::inject_dropout(s, 0, 10.0, 11.0), 500);
  const FusionOptions o = options();
  std::vector<double> queries;
  for (int k = 0; k <= 150; ++k) queries.push_back(9.9 + 0.01 * k);
  const FusionRun r = fuse(s, queries, d().T_H1_C, d().T_H2_C, o, "eskf");
  const double last_sample = 10.0 - 1.0 / scenario_->rates.tracking_hz;
  double previous_trace = 0.0;
  for (const CameraEstimate& e : r.estimates) {
    if (e.t_s < last_sample || e.t_s >= 11.0) {
      EXPECT_TRUE(e.valid) << e.t_s;
    } else if (e.t_s - last_sample <= o.timeout_s) {
      EXPECT_TRUE(e.valid) << e.t_s;
      const double trace = e.covariance.trace();
      EXPECT_GT(trace, previous_trace) << e.t_s;  // prediction only: it grows
      previous_trace = trace;
    } else {
      EXPECT_FALSE(e.valid) << e.t_s;
      EXPECT_EQ(e.status, CameraEstimate::Status::kTimedOut) << e.t_s;
    }
  }
}

TEST_F(FaultHandling, OutOfOrderRepeatedNanNonUnitAndFlaggedSamplesAreCountedExactly) {
  struct Case {
    const char* name;
    Rejection reason;
    std::function<long(std::vector<PoseSample>&)> inject;
  };
  const std::vector<Case> cases = {
      {"reorder", Rejection::kOutOfOrder, [](auto& s) { return sim::inject_reordering(s, 0, 0.02, 7); }},
      {"repeat", Rejection::kRepeatedTimestamp, [](auto& s) { return sim::inject_repeats(s, 0, 0.02, 7); }},
      {"nan", Rejection::kNonFinite, [](auto& s) { return sim::inject_nans(s, 0, 0.02, 7); }},
      {"quaternion", Rejection::kInvalidRotation,
       [](auto& s) { return sim::inject_non_unit_quaternions(s, 0, 0.02, 1.05, 7); }},
      {"invalid", Rejection::kFlaggedInvalid, [](auto& s) { return sim::inject_invalid_flags(s, 0, 0.02, 7); }},
  };
  for (const Case& c : cases) {
    std::vector<PoseSample> s = stream();
    const long injected = c.inject(s);
    // 2 % of the 10002 samples (of the 5001 stamp boundaries for a reordering): 100 to
    // 200 expected (Poisson, sd 10 to 14), so always more than 40.
    EXPECT_GT(injected, 40) << c.name;
    const FusionRun r = run(s);
    EXPECT_EQ(r.counters[c.reason], injected) << c.name;
    for (int k = 0; k < kRejectionCount; ++k) {
      const auto other = static_cast<Rejection>(k);
      if (other == Rejection::kUnconfirmed) {
        EXPECT_LE(r.counters[other], 1) << c.name << " (at most the start-up sample)";
      } else if (other != c.reason && other != Rejection::kOutlier) {
        EXPECT_EQ(r.counters[other], 0) << c.name << " " << to_string(other);
      }
    }
    EXPECT_EQ(r.counters.received, r.counters.accepted + r.counters.total_rejected()) << c.name;
    for (const CameraEstimate& e : r.estimates) ASSERT_TRUE(e.valid) << c.name << " " << e.t_s;
    EXPECT_LT(max_nees(r, 5.0, 20.0), kNeesMax) << c.name;
  }
}

// A jump of one controller (2 cm and 1 deg for 0.5 s): every jumped sample is gated, the
// camera pose stays consistent. The paper's UKF, which has no gate of its own, is pulled
// away; the motion-model check every filter's pose passes (streaming_fusion.h) marks those
// poses implausible, so none of its valid poses is inconsistent either.
TEST_F(FaultHandling, AJumpOfOneControllerIsGatedAsAnOutlier) {
  std::vector<PoseSample> s = stream();
  Vector6d jump;
  jump << 0.02, 0.0, 0.0, 0.0, 0.0, M_PI / 180.0;
  const long jumped = sim::inject_jump(s, 1, 10.0, 10.5, se3::exp(jump));
  EXPECT_EQ(jumped, 125);
  FusionOptions o = options();
  StreamingFusion fusion(make_filter("eskf", o), d().T_H1_C, d().T_H2_C, o);
  long gated_jumps = 0;
  for (const PoseSample& sample : s) {
    const PushResult result = fusion.push(sample);
    // Refused as a jump from its predecessor, gated as an outlier, or (once a streak of
    // outliers runs) refused until controller 2 agrees: either way it is not used.
    if (sample.device == 1 && sample.t_s >= 10.0 && sample.t_s < 10.5) {
      gated_jumps += result.rejection == Rejection::kOutlier || result.rejection == Rejection::kUnconfirmed ||
                     result.rejection == Rejection::kDiscontinuous;
    }
  }
  EXPECT_EQ(gated_jumps, jumped);
  EXPECT_EQ(fusion.counters().reinitializations, 0);
  const FusionRun eskf = run(s);
  EXPECT_LT(max_nees(eskf, 10.0, 10.5), kNeesMax);
  const FusionRun ukf = run(s, "paper-ukf");
  EXPECT_LT(max_nees(ukf, 10.0, 10.5), kNeesMax);
  long implausible = 0;
  for (const CameraEstimate& e : ukf.estimates) {
    implausible += e.t_s >= 10.0 && e.t_s < 10.5 && e.status == CameraEstimate::Status::kImplausible;
  }
  EXPECT_GT(implausible, 0);
}

// The world frame jumps for good (the tracking system re-localised, 5 cm): every sample
// is gated for reinitialize_after_s, then the filter restarts from the new poses.
TEST_F(FaultHandling, APersistentJumpOfBothRestartsTheFilter) {
  std::vector<PoseSample> s = stream();
  const Pose jump = se3::from_rt(Eigen::Matrix3d::Identity(), Eigen::Vector3d(0.05, 0.0, 0.0));
  sim::inject_world_jump(s, 0, 10.0, 1e9, jump);
  const FusionRun r = run(s);
  EXPECT_EQ(r.counters.reinitializations, 1);
  // Refused from 10.0 s for 0.25 s: the 63 stamps 10.000..10.248 of two controllers (the
  // first of each as a jump from its predecessor, the rest as outliers), plus the gates'
  // false alarms elsewhere (1e-4 of 10^4 good samples per gate: about 2; 6 allows for a
  // Poisson(2) count with probability 0.995).
  const double gated = 2.0 * 63;
  const long refused = r.counters[Rejection::kOutlier] + r.counters[Rejection::kDiscontinuous];
  EXPECT_GE(r.counters[Rejection::kDiscontinuous], 2);
  EXPECT_GE(refused, gated);
  EXPECT_LE(refused, gated + 6);
  // After the restart the output follows the moved world: against the moved truth
  // T_jump * T_W_C it is consistent again.
  for (size_t i = 0; i < r.estimates.size(); ++i) {
    const CameraEstimate& e = r.estimates[i];
    if (e.t_s < 12.0) continue;
    ASSERT_LT(pose_nees(e, jump * d().truth_camera[i].pose), kNeesMax) << e.t_s;
  }
}

}  // namespace
}  // namespace camstick::fusion
