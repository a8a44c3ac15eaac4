// E10 on a short run: the start derived from the paper's Table 4, refine on both cases, and
// a report that states only the run's and the paper's numbers.
#include "experiments/refine_experiment.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "experiments/number_check.h"
#include "experiments/paper_values.h"

namespace camstick::experiments {
namespace {

// The closed form of E|b + n| against a Monte Carlo mean over 10^5 draws, whose standard
// error is std|x| / sqrt(10^5) < 1.3 s / 316: 4 of them is below 0.02 s.
TEST(RefineExperiment, MeanNormOfAShiftedGaussianMatchesSampling) {
  std::mt19937_64 rng(5);
  std::normal_distribution<double> n(0.0, 1.0);
  const double s = 2.0;
  for (const double b : {0.0, 0.7, 3.0, 9.0}) {
    double sum = 0.0;
    constexpr int kDraws = 100000;
    for (int i = 0; i < kDraws; ++i) sum += std::hypot(b + s * n(rng), s * n(rng), s * n(rng));
    EXPECT_NEAR(mean_norm_3d(b, s), sum / kDraws, 0.02 * s) << "b = " << b;
  }
}

TEST(RefineExperiment, TheStartIsWhatTable4Implies) {
  const Table4Perturbation p = table4_perturbation();
  EXPECT_NEAR(mean_norm_3d(0.0, p.tracker_sigma_mm), paper::kSimCamerasMeanMm, 1e-12);
  EXPECT_NEAR(mean_norm_3d(p.relative_mm, p.tracker_sigma_mm), paper::kRealCamerasMeanMm, 1e-9);
  EXPECT_NEAR(mean_norm_3d(p.relative_deg, p.tracker_sigma_deg), paper::kRealCamerasMeanDeg, 1e-9);
  EXPECT_NEAR(p.per_controller_mm * std::sqrt(2.0), p.relative_mm, 1e-12);
  // Most of the real deviation is the calibration's: b is above the tracker's own mean.
  EXPECT_GT(p.relative_mm, paper::kSimCamerasMeanMm);
}

TEST(RefineExperiment, ShortRunRefinesBothCasesAndReportsOnlyItsNumbers) {
  ReproduceOptions options;
  options.scenario_dir = std::string(CAMSTICK_SOURCE_DIR) + "/scenarios";
  options.max_duration_s = 40.0;
  options.max_datasets = 1;
  options.figures = false;
  options.progress = false;
  options.jobs = 2;
  const RefineExperimentResult r = run_refine_experiment(options);
  ASSERT_EQ(r.rows.size(), 2u);
  for (const RefineRow& row : r.rows) {
    EXPECT_TRUE(row.converged) << row.case_key;
    EXPECT_GT(row.target_views, 0) << row.case_key;
    EXPECT_LT(row.target_views, row.images) << row.case_key;  // in view for part of the run
    // |translation of exp([rho; phi])| = |J_l(phi) rho| is |rho| to within |phi|^2 |rho|.
    const double phi = r.perturbation.per_controller_deg * 3.14159265358979 / 180.0;
    EXPECT_NEAR(row.x1_start_mm, r.perturbation.per_controller_mm, phi * phi * r.perturbation.per_controller_mm);
    EXPECT_NEAR(row.relative_start_mm, r.perturbation.relative_mm, 1e-9);  // at right angles
    // The relative part is what every image determines: far below its start.
    EXPECT_LT(row.relative_refined_mm, 0.5 * row.relative_start_mm) << row.case_key;
    EXPECT_GT(row.fused_true_valid, 0);
  }
  // With the calibration motion's rotations the refined covariance's 99.99 % radius is
  // below the start (its expected share of halved errors is 1 to the printed digit).
  const RefineRow& rotating = r.rows[1];
  ASSERT_EQ(rotating.case_key, "rotating");
  EXPECT_LT(rotating.x1_refined_mm, rotating.x1_start_mm);
  EXPECT_LT(rotating.x2_refined_mm, rotating.x2_start_mm);
  const ExperimentResult report = report_refine_experiment(r);
  EXPECT_EQ(report.json["datasets"].size(), 2u);
  const auto numbers = unexplained_numbers(report.markdown, report.json, paper::values_json());
  std::string described;
  for (const ReportViolation& v : numbers) described += v.token + " in: " + v.sentence + "\n";
  EXPECT_TRUE(numbers.empty()) << described;
  EXPECT_TRUE(unknown_paper_references(report.markdown).empty());
}

}  // namespace
}  // namespace camstick::experiments
