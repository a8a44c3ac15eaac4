// Plausibility before trust (issue 12, "valid but wrong, exit 0"): each case either is
// refused with an InputError naming the file, or leaves only valid poses that lie within
// 5 sigma of the truth. 5 sigma per axis of the estimate's own covariance: for a
// consistent filter a 5-sigma excursion has probability 6e-7 per axis and image, so over
// the ~100 images x 6 axes of a run a failure means a confident wrong pose, not bad luck.
#include "core/fusion/plausibility.h"
#include "core/io/dataset_io.h"

#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <random>

#include "core/errors.h"
#include "core/fusion/dataset_fusion.h"
#include "core/fusion/filter_registry.h"
#include "core/geometry/se3.h"
#include "core/io/calibration_file.h"
#include "core/io/dataset.h"
#include "tests/core/fusion/fusion_test_support.h"
#include "tests/support/run_camstick.h"
#include "tests/support/temp_dir.h"

namespace camstick::fusion {
namespace {

using ::testing::HasSubstr;

Dataset simulated(const testing::TempDir& dir, double duration_s) {
  sim::Scenario scenario = testing::paper_square(duration_s);
  const sim::SimulatedDataset d = sim::simulate(scenario, 1);
  sim::write_dataset(d, scenario, dir.path() / "ds");
  return io::load_dataset(dir.path() / "ds");
}

CalibrationFile perfect(const Dataset& ds) { return io::read_calibration(ds.directory / "truth/handeye.yaml"); }

/// Counts the valid image poses and asserts each is within 5 sigma of the truth per axis.
long valid_and_within_5_sigma(const Dataset& ds, const DatasetFusion& r, const std::string& label) {
  long valid = 0;
  for (size_t k = 0; k < ds.images.size(); ++k) {
    const CameraEstimate& e = r.at_images[k];
    if (!e.valid) continue;
    ++valid;
    const Vector6d xi = se3::log(e.T_W_C.inverse() * ds.truth->camera_at_images[k].pose);
    for (int i = 0; i < 6; ++i) {
      EXPECT_LT(std::abs(xi[i]), 5.0 * std::sqrt(e.covariance(i, i)))
          << label << ": image " << k << " at " << e.t_s << " s, axis " << i << ", error " << xi[i];
    }
  }
  return valid;
}

TEST(Plausibility, IdentityCalibrationIsRefusedNamingTheFile) {
  const testing::TempDir dir;
  const Dataset ds = simulated(dir, 6.0);
  CalibrationFile identity;  // T_H1_C = T_H2_C = identity
  try {
    fuse_dataset(ds, identity, FusionOptions{}, "eskf", false, "identity.yaml");
    FAIL() << "identity calibration accepted";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("identity.yaml: does not fit"));
    EXPECT_THAT(e.what(), HasSubstr("beyond the gate"));
  }
}

TEST(Plausibility, HugeCalibrationTranslationIsRefused) {
  const testing::TempDir dir;
  const Dataset ds = simulated(dir, 4.0);
  CalibrationFile huge = perfect(ds);
  huge.T_H1_C.translation().x() = 1e300;
  try {
    fuse_dataset(ds, huge, FusionOptions{}, "eskf", false, "huge.yaml");
    FAIL() << "1e300 m accepted";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("huge.yaml: T_H1_C translation is 1e+300 m"));
  }
}

TEST(Plausibility, EmptyControllerFileIsAnError) {
  const testing::TempDir dir;
  Dataset ds = simulated(dir, 4.0);
  ds.controller_2.clear();
  EXPECT_THROW(
      {
        try {
          fuse_dataset(ds, perfect(ds), FusionOptions{}, "eskf", false);
        } catch (const InputError& e) {
          EXPECT_THAT(e.what(), HasSubstr("tracking/controller_2.tum: no samples"));
          throw;
        }
      },
      InputError);
}

TEST(Plausibility, ClocksThatNeverOverlapAreAnErrorNamingBothRanges) {
  const testing::TempDir dir;
  Dataset ds = simulated(dir, 4.0);
  for (ImageStamp& image : ds.images) image.t_s += 1000.0;
  try {
    fuse_dataset(ds, perfect(ds), FusionOptions{}, "eskf", false);
    FAIL() << "disjoint clocks accepted";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("images/images.csv: image stamps 1000."));
    EXPECT_THAT(e.what(), HasSubstr("never overlap the tracking stamps 0.000000.."));
  }
}

TEST(Plausibility, ControllerWithEverySampleRejectedIsAnError) {
  const testing::TempDir dir;
  Dataset ds = simulated(dir, 4.0);
  for (StampedPose& s : ds.controller_2) s.pose.translation().x() = std::nan("");
  try {
    fuse_dataset(ds, perfect(ds), FusionOptions{}, "eskf", false);
    FAIL() << "a controller with every sample rejected was accepted";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("tracking/controller_2.tum: none of its 1001 samples was used"));
    EXPECT_THAT(e.what(), HasSubstr("(rejected: non_finite 1001; unconfirmed 1001;"));
  }
}

// Controller 2 missing for 10 s, and controller 1 jumping 5 cm inside that gap: nothing
// can say which of "controller 1 jumped" and "the stick moved" is true until controller 2
// returns, so the poses in the jump must be invalid, never confident and 5 cm off.
Dataset gap_and_jump(const testing::TempDir& dir) {
  Dataset ds = simulated(dir, 16.0);
  Trajectory kept;
  for (const StampedPose& s : ds.controller_2) {
    if (s.t_s < 3.0 || s.t_s >= 13.0) kept.push_back(s);
  }
  ds.controller_2 = kept;
  for (StampedPose& s : ds.controller_1) {
    if (s.t_s >= 8.0 && s.t_s < 13.0) s.pose.translation().z() += 0.05;
  }
  return ds;
}

TEST(Plausibility, JumpOfTheOnlyControllerInAGapNeverGivesAConfidentWrongPose) {
  const testing::TempDir dir;
  const Dataset ds = gap_and_jump(dir);
  for (const char* filter : {"eskf", "average", "controller1"}) {
    const DatasetFusion r = fuse_dataset(ds, perfect(ds), FusionOptions{}, filter, false);
    const long valid = valid_and_within_5_sigma(ds, r, filter);
    EXPECT_GT(valid, 0) << filter;  // the images outside the jump stay valid
  }
  const DatasetFusion smoothed = fuse_dataset(ds, perfect(ds), FusionOptions{}, "eskf", true);
  valid_and_within_5_sigma(ds, smoothed, "rts-eskf");
}

// paper-ukf's covariance with one controller is wide (sigma ~10 mm along z), so its own
// innovation would let the first 5 cm jumped sample through; the jump from controller 1's
// previous sample (12.5 m/s for one 4 ms step) is what refuses it.
TEST(Plausibility, PaperUkfJumpOfTheOnlyControllerInAGap) {
  const testing::TempDir dir;
  const Dataset ds = gap_and_jump(dir);
  const DatasetFusion r = fuse_dataset(ds, perfect(ds), FusionOptions{}, "paper-ukf", false);
  EXPECT_GT(valid_and_within_5_sigma(ds, r, "paper-ukf"), 0);
  EXPECT_GT(r.counters[Rejection::kDiscontinuous], 0);
}

// A 50 cm jump of one controller for 2 s with both present: the filters without a gate
// of their own (paper-ukf, average) are gated by the driver.
TEST(Plausibility, FiftyCentimetreJumpIsGatedForEveryFilter) {
  const testing::TempDir dir;
  Dataset ds = simulated(dir, 8.0);
  for (StampedPose& s : ds.controller_1) {
    if (s.t_s >= 3.0 && s.t_s < 5.0) s.pose.translation().x() += 0.5;
  }
  for (const char* filter : {"paper-ukf", "average", "eskf"}) {
    const DatasetFusion r = fuse_dataset(ds, perfect(ds), FusionOptions{}, filter, false);
    const long valid = valid_and_within_5_sigma(ds, r, filter);
    // Valid images stay (paper-ukf measured 20 of 61: after the jump its covariance must
    // shrink below the bound again); none of them may be wrong (checked above).
    EXPECT_GT(valid, 0) << filter;
    EXPECT_GT(r.counters[Rejection::kOutlier], 0) << filter;
  }
}

// Faults the driver's gate lets through, because they are small against the motion it
// allows between samples (issue 27, 3): a 2-3 cm jump of one controller with both present,
// and with controller 2 missing a 1 cm jump. A filter without a motion model of its own
// (the baselines, paper-ukf, rl-ukf) followed them at millimetre sigmas; every filter's
// valid pose must pass the same motion-model check (streaming_fusion.h), so none may lie
// beyond 5 sigma of the truth.
Dataset jumped(const testing::TempDir& dir, double jump_m, bool controller_2_missing) {
  Dataset ds = simulated(dir, 16.0);
  if (controller_2_missing) {
    Trajectory kept;
    for (const StampedPose& s : ds.controller_2) {
      if (s.t_s < 3.0 || s.t_s >= 13.0) kept.push_back(s);
    }
    ds.controller_2 = kept;
  }
  for (StampedPose& s : ds.controller_1) {
    if (s.t_s >= 8.0 && s.t_s < 10.0) s.pose.translation().z() += jump_m;
  }
  return ds;
}

TEST(Plausibility, SmallJumpsNeverGiveAConfidentWrongPoseForAnyFilter) {
  struct Case {
    double jump_m;
    bool controller_2_missing;
  };
  for (const Case c : {Case{0.02, false}, Case{0.03, false}, Case{0.01, true}}) {
    const testing::TempDir dir;
    const Dataset ds = jumped(dir, c.jump_m, c.controller_2_missing);
    for (const FilterDescriptor& filter : filter_descriptors()) {
      // No IMU stream in the dataset, and no correlation time in the options.
      if (filter.uses_imu || filter.error_model == TrackerErrorModel::kGaussMarkov) continue;
      const std::string label =
          fmt::format("{}, {} m jump{}", filter.name, c.jump_m, c.controller_2_missing ? ", controller 2 missing" : "");
      const DatasetFusion r = fuse_dataset(ds, perfect(ds), FusionOptions{}, filter.name, false);
      const long valid = valid_and_within_5_sigma(ds, r, label);
      EXPECT_GT(valid, 0) << label;  // the images away from the fault stay valid
    }
  }
}

// The check that makes those poses invalid says so by name, and only for the filters
// without a gate of their own.
TEST(Plausibility, PosesThatFailTheMotionModelCheckAreImplausible) {
  const testing::TempDir dir;
  const Dataset ds = jumped(dir, 0.01, true);
  for (const char* name : {"average", "controller1", "eskf"}) {
    const DatasetFusion r = fuse_dataset(ds, perfect(ds), FusionOptions{}, name, false);
    long implausible = 0;
    for (const CameraEstimate& e : r.at_images) implausible += e.status == CameraEstimate::Status::kImplausible;
    if (filter_descriptor(name).gates_itself) {
      EXPECT_EQ(implausible, 0) << name;
    } else {
      EXPECT_GT(implausible, 0) << name;
    }
  }
}

// The single-controller baselines from the command line: the other controller is unused
// by design, not an error (issue 27, 3: they always exited 2).
TEST(Plausibility, SingleControllerBaselinesRunFromTheCommand) {
  const testing::TempDir dir;
  const Dataset ds = simulated(dir, 4.0);
  for (const char* name : {"controller1", "controller2"}) {
    const auto out = dir.path() / name;
    const testing::CommandRun r =
        testing::run_camstick({"fuse", ds.directory.string(), "--calib", (ds.directory / "truth/handeye.yaml").string(),
                               "--filter", name, "--out", out.string()});
    EXPECT_EQ(r.exit_code, 0) << name << ": " << r.output;
    EXPECT_TRUE(std::filesystem::exists(out / "groundtruth_per_image.csv")) << name;
  }
}

TEST(Plausibility, EstimateBeyondTheCovarianceBoundIsInvalid) {
  FusionOptions o;
  CameraEstimate e;
  e.valid = true;
  e.status = CameraEstimate::Status::kValid;
  e.covariance = Matrix6d::Identity() * 1e-6;  // 1 mm, 1 mrad
  apply_validity_bounds(e, o);
  EXPECT_TRUE(e.valid);
  e.covariance(2, 2) = std::pow(2.0 * o.max_position_sigma_m, 2);
  apply_validity_bounds(e, o);
  EXPECT_FALSE(e.valid);
  EXPECT_EQ(e.status, CameraEstimate::Status::kUncertain);
  CameraEstimate nan_covariance;
  nan_covariance.valid = true;
  nan_covariance.covariance(0, 0) = std::nan("");
  apply_validity_bounds(nan_covariance, o);
  EXPECT_FALSE(nan_covariance.valid);
}

// The command: the identity calibration exits 2 with the file named.
TEST(Plausibility, FuseCommandRefusesAnIdentityCalibration) {
  const testing::TempDir dir;
  const Dataset ds = simulated(dir, 4.0);
  CalibrationFile identity;
  const auto calibration = dir.path() / "identity.yaml";
  io::write_calibration(calibration, identity);
  const testing::CommandRun r = testing::run_camstick({"fuse", ds.directory.string(), "--calib", calibration.string()});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("camstick: error: " + calibration.string() + ": does not fit"));
  EXPECT_FALSE(std::filesystem::exists(ds.directory / "fused"));
}

TEST(AgreementMahalanobis, ADiagonalSumGivesTheFactorisationsNumberBitForBit) {
  // The driver's continuity check sums two diagonal covariances and a diagonal allowance:
  // its shortcut must give exactly what the LDLT solve gives, and a full S must too.
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0.5, 2.0);
  for (int trial = 0; trial < 200; ++trial) {
    Vector6d xi_a, xi_b, va, vb;
    for (int i = 0; i < 6; ++i) {
      xi_a[i] = (u(rng) - 1.25) * 1e-3;
      xi_b[i] = (u(rng) - 1.25) * 1e-3;
      va[i] = u(rng) * (i < 3 ? 1e-6 : 3e-6);
      vb[i] = u(rng) * (i < 3 ? 1e-6 : 3e-6);
    }
    const Pose a = se3::exp(xi_a), b = se3::exp(xi_b);
    const Matrix6d Ca = va.asDiagonal(), Cb = vb.asDiagonal();
    const Vector6d xi = se3::log(a.inverse() * b);
    const Matrix6d S = Ca + Cb;
    EXPECT_EQ(agreement_mahalanobis2(a, Ca, b, Cb), xi.dot(S.ldlt().solve(xi))) << trial;
    Matrix6d full = Ca;
    full(0, 4) = full(4, 0) = 0.3 * std::sqrt(Ca(0, 0) * Ca(4, 4));
    const Matrix6d S_full = full + Cb;
    EXPECT_EQ(agreement_mahalanobis2(a, full, b, Cb), xi.dot(S_full.ldlt().solve(xi))) << trial;
  }
}

}  // namespace
}  // namespace camstick::fusion
