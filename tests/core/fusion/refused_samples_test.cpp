// A sample the content check refuses carries no time (sample_check.h's carries_time):
// every filter, the smoother and the dataset-level run give, bit for bit, the answers of
// the stream without it, and only the counters see it. The refused samples are the
// worst case for a clock: stamped ahead of the samples that follow them (1 s, 0.5 s,
// 40 ms), and one with a NaN stamp. Before the rule, the queries up to such a stamp were
// answered before the valid samples that follow it (eskf lost a quarter of its valid
// answers to one flagged sample 1 s ahead), and IMU samples up to it were pushed early.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "core/fusion/dataset_fusion.h"
#include "core/fusion/filter_registry.h"
#include "core/fusion/offline_fusion.h"
#include "core/fusion/prepared_stream.h"
#include "tests/core/fusion/fusion_test_support.h"

namespace camstick::fusion {
namespace {

/// `clean` with four samples the content check refuses, each inserted after the sample
/// at `where` (a fraction of the stream) and stamped `ahead_s` after it.
std::vector<PoseSample> with_refused_samples(const std::vector<PoseSample>& clean) {
  std::vector<PoseSample> s = clean;
  const auto insert_after = [&](double where, double ahead_s, auto&& spoil) {
    const size_t k = static_cast<size_t>(where * static_cast<double>(s.size()));
    PoseSample bad = s[k];
    bad.t_s += ahead_s;
    spoil(bad);
    s.insert(s.begin() + static_cast<long>(k) + 1, bad);
  };
  insert_after(0.2, 1.0, [](PoseSample& p) { p.valid = false; });
  insert_after(0.4, 0.5, [](PoseSample& p) { p.device = 3; });
  insert_after(0.6, 0.04, [](PoseSample& p) { p.T_W_H.translation().x() = std::numeric_limits<double>::quiet_NaN(); });
  insert_after(0.8, 0.0, [](PoseSample& p) { p.t_s = std::numeric_limits<double>::quiet_NaN(); });
  return s;
}

void expect_same_answers(const std::vector<CameraEstimate>& a, const std::vector<CameraEstimate>& b,
                         const std::string& name) {
  ASSERT_EQ(a.size(), b.size()) << name;
  for (size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a[i].valid, b[i].valid) << name << " at " << a[i].t_s;
    ASSERT_EQ(a[i].status, b[i].status) << name << " at " << a[i].t_s;
    ASSERT_EQ(std::memcmp(a[i].T_W_C.matrix().data(), b[i].T_W_C.matrix().data(), 16 * sizeof(double)), 0)
        << name << " at " << a[i].t_s;
    ASSERT_EQ(std::memcmp(a[i].covariance.data(), b[i].covariance.data(), 36 * sizeof(double)), 0)
        << name << " at " << a[i].t_s;
  }
}

/// The counters of the run with the refused samples: those of the clean run plus the four
/// samples, each counted under its reason.
void expect_counted_once_each(const FusionCounters& with, const FusionCounters& clean, const std::string& name) {
  EXPECT_EQ(with.received, clean.received + 4) << name;
  EXPECT_EQ(with.accepted, clean.accepted) << name;
  EXPECT_EQ(with.not_used, clean.not_used) << name;
  EXPECT_EQ(with.reinitializations, clean.reinitializations) << name;
  EXPECT_EQ(with.accepted_by_device, clean.accepted_by_device) << name;
  EXPECT_EQ(with[Rejection::kFlaggedInvalid], clean[Rejection::kFlaggedInvalid] + 1) << name;
  EXPECT_EQ(with[Rejection::kUnknownDevice], clean[Rejection::kUnknownDevice] + 1) << name;
  EXPECT_EQ(with[Rejection::kNonFinite], clean[Rejection::kNonFinite] + 2) << name;
  EXPECT_EQ(with.total_rejected(), clean.total_rejected() + 4) << name;
}

class RefusedSamples : public ::testing::Test {
 protected:
  void SetUp() override {
    scenario_ = testing::paper_square(8.0);
    d_ = sim::simulate(scenario_, 1);
    options_ = testing::fusion_options_of(scenario_);
    options_.controller_noise.correlation_time_s = 0.5;  // for eskf-gm; the other filters ignore it
    clean_ = d_.measured.pose_stream();
    with_ = with_refused_samples(clean_);
    imu_ = d_.measured.imu_stream();
    for (const StampedPose& s : d_.truth_camera_at_images) images_.push_back(s.t_s);
  }
  sim::Scenario scenario_;
  sim::SimulatedDataset d_;
  FusionOptions options_;
  std::vector<PoseSample> clean_, with_;
  std::vector<ImuSample> imu_;
  std::vector<double> images_;
};

TEST_F(RefusedSamples, AreNoTrackingStamps) {
  const std::vector<double> clean = tracking_stamps(clean_), with = tracking_stamps(with_);
  ASSERT_EQ(with.size(), clean.size());
  for (size_t i = 0; i < clean.size(); ++i) ASSERT_EQ(with[i], clean[i]) << i;
}

TEST_F(RefusedSamples, EveryFilterAndTheSmootherAnswerAsWithoutThem) {
  for (const bool smooth : {false, true}) {
    for (const std::string& name : smooth ? std::vector<std::string>{"eskf", "eskf-gm"} : filter_names()) {
      const std::string label = smooth ? "rts-" + name : name;
      const DatasetFusion clean =
          fuse_at_tracking_and_images(clean_, imu_, images_, d_.T_H1_C, d_.T_H2_C, options_, name, smooth);
      const DatasetFusion with =
          fuse_at_tracking_and_images(with_, imu_, images_, d_.T_H1_C, d_.T_H2_C, options_, name, smooth);
      expect_same_answers(with.at_tracking, clean.at_tracking, label);
      expect_same_answers(with.at_images, clean.at_images, label);
      expect_counted_once_each(with.counters, clean.counters, label);
      EXPECT_EQ(with.imu_not_used, clean.imu_not_used) << label;
      long valid = 0;
      for (const CameraEstimate& e : clean.at_images) valid += e.valid;
      EXPECT_GT(valid, static_cast<long>(images_.size()) / 4) << label << ": the clean run must answer";
    }
  }
}

TEST_F(RefusedSamples, APreparedStreamAnswersAsWithoutThem) {
  std::vector<double> queries = tracking_stamps(clean_);
  const PreparedStream prepared(with_, d_.T_H1_C, d_.T_H2_C, options_);
  const FusionRun clean = fuse(clean_, imu_, queries, d_.T_H1_C, d_.T_H2_C, options_, "eskf");
  const FusionRun with = fuse(prepared, imu_, queries, d_.T_H1_C, d_.T_H2_C, options_, "eskf");
  expect_same_answers(with.estimates, clean.estimates, "eskf");
  expect_counted_once_each(with.counters, clean.counters, "eskf");
  const FusionRun clean_smoothed = smooth(clean_, queries, d_.T_H1_C, d_.T_H2_C, options_);
  const FusionRun smoothed = smooth(prepared, queries, d_.T_H1_C, d_.T_H2_C, options_);
  expect_same_answers(smoothed.estimates, clean_smoothed.estimates, "rts-eskf");
  expect_counted_once_each(smoothed.counters, clean_smoothed.counters, "rts-eskf");
}

}  // namespace
}  // namespace camstick::fusion
