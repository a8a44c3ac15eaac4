#include "core/handeye/sample.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <limits>

#include "core/errors.h"
#include "core/geometry/pose_ops.h"
#include "core/geometry/se3.h"
#include "core/geometry/so3.h"

namespace camstick::handeye {
namespace {

// Translation linear in time and rotation at a constant rate about a fixed axis: linear
// interpolation and slerp reproduce such a motion exactly between any two samples.
Pose motion(double t) {
  return se3::from_rt(so3::exp(Eigen::Vector3d(0.2, -0.5, 0.3) * t), Eigen::Vector3d(0.1, -0.05, 0.02) * t);
}

Trajectory track(double rate_hz, double t0, double t1, const Pose& offset = Pose::Identity()) {
  Trajectory out;
  for (long k = 0;; ++k) {
    const double t = t0 + k / rate_hz;
    if (t > t1 + 1e-12) break;
    out.push_back({t, motion(t) * offset});
  }
  return out;
}

Trajectory observations(const std::vector<double>& stamps) {
  Trajectory out;
  for (double t : stamps)
    out.push_back({t, se3::from_rt(so3::exp(Eigen::Vector3d(0.0, 0.1, 0.0)), Eigen::Vector3d(0.0, 0.0, 0.6))});
  return out;
}

// A rotation-only offset keeps controller 2's motion of the same exact-to-interpolate kind
// (a translated origin would swing on a lever, which interpolation only approximates).
const Pose kOffset2 = se3::from_rt(so3::exp(Eigen::Vector3d(0.0, 0.0, 3.1)), Eigen::Vector3d::Zero());

TEST(HandEyeSamples, InterpolatesControllerPosesAtTheImageStamp) {
  const SampleSet set = build_samples(track(250, 0, 2), track(250, 0, 2, kOffset2), observations({0.0131, 0.5, 1.9999}),
                                      {}, SampleOptions{});
  ASSERT_EQ(set.samples.size(), 3u);
  for (const HandEyeSample& s : set.samples) {
    const PoseError e1 = pose_error(motion(s.t_s), s.T_W_H1);
    const PoseError e2 = pose_error(motion(s.t_s) * kOffset2, s.T_W_H2);
    // Exact up to rounding of one slerp and one lerp.
    EXPECT_LT(e1.translation_m, 1e-12);
    EXPECT_LT(e1.rotation_rad, 1e-12);
    EXPECT_LT(e2.translation_m, 1e-12);
    EXPECT_LT(e2.rotation_rad, 1e-12);
  }
  EXPECT_EQ(set.rejected_count(), 0);
}

TEST(HandEyeSamples, VarianceScaleOfTheInterpolation) {
  // 0.5 s is a tracking stamp (scale 1); 0.002 s is halfway between 0 and 0.004 s
  // ((1/2)^2 + (1/2)^2 = 1/2); 0.001 s a quarter of the way (9/16 + 1/16 = 5/8).
  const SampleSet set =
      build_samples(track(250, 0, 1), track(250, 0, 1), observations({0.001, 0.002, 0.5}), {}, SampleOptions{});
  ASSERT_EQ(set.samples.size(), 3u);
  EXPECT_NEAR(set.samples[0].variance_scale_H1, 0.625, 1e-9);
  EXPECT_NEAR(set.samples[1].variance_scale_H1, 0.5, 1e-9);
  EXPECT_DOUBLE_EQ(set.samples[2].variance_scale_H1, 1.0);
  EXPECT_DOUBLE_EQ(set.samples[2].variance_scale_H2, 1.0);
}

TEST(HandEyeSamples, ImagesWithoutTrackingAreCountedPerController) {
  // Controller 1 tracked from 0.5 s, controller 2 until 1.5 s: the image at 0.2 s has no
  // controller-1 neighbour before it, the one at 1.8 s no controller-2 neighbour after it.
  const SampleSet set =
      build_samples(track(250, 0.5, 2), track(250, 0, 1.5), observations({0.2, 1.0, 1.8}), {}, SampleOptions{});
  EXPECT_EQ(set.samples.size(), 1u);
  EXPECT_EQ(set.rejected.at(reason::kNoTracking1), 1);
  EXPECT_EQ(set.rejected.at(reason::kNoTracking2), 1);
}

TEST(HandEyeSamples, TrackingGapsAreCounted) {
  Trajectory c1 = track(250, 0, 2);
  // Remove 0.9-1.1 s of controller 1: the image at 1.0 s has neighbours 0.2 s apart.
  std::erase_if(c1, [](const StampedPose& s) { return s.t_s > 0.9 && s.t_s < 1.1; });
  const SampleSet set = build_samples(c1, track(250, 0, 2), observations({0.5, 1.0, 1.5}), {}, SampleOptions{});
  EXPECT_EQ(set.samples.size(), 2u);
  EXPECT_EQ(set.rejected.at(reason::kTrackingGap1), 1);
  SampleOptions wide;
  wide.max_tracking_gap_s = 0.5;
  EXPECT_EQ(build_samples(c1, track(250, 0, 2), observations({0.5, 1.0, 1.5}), {}, wide).samples.size(), 3u);
}

TEST(HandEyeSamples, NonFinitePosesAreCounted) {
  Trajectory c2 = track(250, 0, 2);
  c2[125].pose.matrix()(1, 3) = std::numeric_limits<double>::quiet_NaN();  // t = 0.5 s
  Trajectory targets = observations({0.501, 1.0, 1.5});
  targets[2].pose.matrix()(0, 0) = std::numeric_limits<double>::infinity();
  const SampleSet set = build_samples(track(250, 0, 2), c2, targets, {}, SampleOptions{});
  ASSERT_EQ(set.samples.size(), 1u);
  EXPECT_DOUBLE_EQ(set.samples[0].t_s, 1.0);
  EXPECT_EQ(set.rejected.at(reason::kNonFinitePose), 2);
}

TEST(HandEyeSamples, ImagesWithoutTargetAreCounted) {
  const std::vector<ImageStamp> images = {{0.1, "a.png"}, {0.2, "b.png"}, {0.3, "c.png"}, {0.4, "d.png"}};
  const SampleSet set =
      build_samples(track(250, 0, 1), track(250, 0, 1), observations({0.2, 0.4}), images, SampleOptions{});
  EXPECT_EQ(set.samples.size(), 2u);
  EXPECT_EQ(set.rejected.at(reason::kTargetNotDetected), 2);
  EXPECT_EQ(set.rejected_count(), 2);
}

TEST(HandEyeSamples, ValidatesItsOptions) {
  SampleOptions bad;
  bad.max_tracking_gap_s = 0.0;
  try {
    build_samples({}, {}, {}, {}, bad);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("calibration.max_tracking_gap_s = 0 (expected a finite time > 0 s)"));
  }
}

}  // namespace
}  // namespace camstick::handeye
