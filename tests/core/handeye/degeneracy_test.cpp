#include "core/handeye/degeneracy.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <limits>

#include "core/errors.h"
#include "core/handeye/joint_refinement.h"
#include "core/handeye/procedure.h"
#include "core/handeye/solver.h"
#include "tests/core/handeye/solver_test_support.h"

namespace camstick::handeye::testing {
namespace {

using ::testing::HasSubstr;

template <typename Error, typename F>
std::string message_of(F&& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected an exception";
  return "";
}

std::string solve_message(const SyntheticSpec& spec) {
  const auto samples = make_samples(spec);
  return message_of<DegenerateInputError>([&] {
    solve_handeye(controller_poses(samples, 1), target_poses(samples), "tsai", MotionCheckOptions{});
  });
}

TEST(HandEyeDegeneracy, TooFewSamples) {
  SyntheticSpec spec;
  spec.samples = 2;
  EXPECT_THAT(solve_message(spec), HasSubstr("too few samples for a hand-eye calibration: 2 (expected at least 3)"));
}

TEST(HandEyeDegeneracy, PureTranslationWithoutNoise) {
  SyntheticSpec spec;
  spec.motion = Motion::kPureTranslation;
  EXPECT_THAT(solve_message(spec), HasSubstr("the motion is a pure translation: no two of the 50 samples differ by "
                                             "1 deg of rotation or more (largest 0.000 deg)"));
}

// With the paper's 0.1 deg per axis on both poses, a pair of a pure translation rotates
// by about 0.1 * sqrt(2) * sqrt(3) = 0.25 deg, far below the 1 deg pair threshold.
TEST(HandEyeDegeneracy, PureTranslationWithNoise) {
  SyntheticSpec spec = paper_noise_spec(3);
  spec.motion = Motion::kPureTranslation;
  EXPECT_THAT(solve_message(spec), HasSubstr("the motion is a pure translation"));
}

// +-1 deg per axis: pairs differ by at most 2 sqrt(3) = 3.5 deg (< 5 deg), yet many
// exceed the 1 deg pair threshold, so it is "too little", not "none".
TEST(HandEyeDegeneracy, TooLittleRotation) {
  SyntheticSpec spec;
  spec.rotation_amplitude_deg = 1.0;
  EXPECT_THAT(solve_message(spec), HasSubstr("too little rotation: the largest rotation between two samples is"));
  EXPECT_THAT(solve_message(spec), HasSubstr("(expected at least 5 deg)"));
}

TEST(HandEyeDegeneracy, RotationAboutOneAxis) {
  SyntheticSpec spec;
  spec.motion = Motion::kOneAxis;
  EXPECT_THAT(solve_message(spec), HasSubstr("rotation about one axis only"));
  EXPECT_THAT(solve_message(spec), HasSubstr("also rotate about an axis perpendicular to it"));
}

// With noise the axes scatter by about 0.25 deg / 20 deg = 0.7 deg (< 5 deg).
TEST(HandEyeDegeneracy, RotationAboutOneAxisWithNoise) {
  SyntheticSpec spec = paper_noise_spec(4);
  spec.motion = Motion::kOneAxis;
  EXPECT_THAT(solve_message(spec), HasSubstr("rotation about one axis only"));
}

TEST(HandEyeDegeneracy, ThreeAxisMotionPassesWithItsSpread) {
  const auto samples = make_samples(SyntheticSpec{});
  const PairSet pairs = make_motion_pairs(controller_poses(samples, 1), target_poses(samples), MotionCheckOptions{});
  const MotionSummary s = check_motion(pairs, 50, MotionCheckOptions{});
  // Uniform +-20 deg on three axes: the rotation vectors spread about evenly, so the
  // second axis is far above the 5 deg threshold (atan(1) = 45 deg for an even spread).
  EXPECT_GT(s.axis_spread_rad, 30.0 * kDeg);
}

TEST(HandEyeDegeneracy, NonFinitePoseIsAnInputError) {
  auto samples = make_samples(SyntheticSpec{});
  samples[3].T_W_H1.matrix()(0, 3) = std::numeric_limits<double>::quiet_NaN();
  const std::string message = message_of<InputError>([&] {
    solve_handeye(controller_poses(samples, 1), target_poses(samples), "tsai", MotionCheckOptions{});
  });
  EXPECT_THAT(message, HasSubstr("hand-eye sample 3: T_W_H has non-finite entries"));
}

TEST(HandEyeDegeneracy, MismatchedInputsAreAnInputError) {
  const auto samples = make_samples(SyntheticSpec{});
  auto targets = target_poses(samples);
  targets.pop_back();
  const std::string message = message_of<InputError>(
      [&] { solve_handeye(controller_poses(samples, 1), targets, "tsai", MotionCheckOptions{}); });
  EXPECT_THAT(message, HasSubstr("50 controller poses but 49 target poses"));
}

TEST(HandEyeDegeneracy, UnknownSolverIsAnInputError) {
  const auto samples = make_samples(SyntheticSpec{});
  const std::string message = message_of<InputError>(
      [&] { solve_handeye(controller_poses(samples, 1), target_poses(samples), "horaud", MotionCheckOptions{}); });
  EXPECT_THAT(message, HasSubstr("hand-eye solver 'horaud' (expected one of: tsai, park, daniilidis"));
}

TEST(HandEyeDegeneracy, ProcedureNamesTheDegenerateSet) {
  SyntheticSpec spec;
  spec.samples = 40;
  spec.motion = Motion::kOneAxis;
  CalibrationOptions options;
  options.set_count = 2;
  options.set_size = 20;
  const std::string message =
      message_of<DegenerateInputError>([&] { calibrate(make_samples(spec), options); });
  EXPECT_THAT(message, HasSubstr("set 1 of 2, controller 1: rotation about one axis only"));
}

TEST(HandEyeDegeneracy, ProcedureNeedsEnoughSamplesForOneSet) {
  CalibrationOptions options;
  options.set_size = 60;
  const std::string message = message_of<InputError>([&] { calibrate(make_samples(SyntheticSpec{}), options); });
  EXPECT_THAT(message, HasSubstr("50 usable samples for sets of 60 (expected at least 60)"));
}

// Rotation about one axis leaves the translation of X along that axis free (together
// with T_W_B): the joint problem is singular and must say so, not return a number.
TEST(HandEyeDegeneracy, JointRefinementOfOneAxisMotionIsRankDeficient) {
  SyntheticSpec spec;
  spec.motion = Motion::kOneAxis;
  const SyntheticTruth truth;
  const auto samples = make_samples(spec, truth);
  const std::string message = message_of<DegenerateInputError>(
      [&] { refine_jointly(samples, truth.X_1, truth.X_2, JointOptions{}); });
  EXPECT_THAT(message, HasSubstr("joint hand-eye refinement: the covariance is rank deficient"));
}

}  // namespace
}  // namespace camstick::handeye::testing
