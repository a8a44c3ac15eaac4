#include "core/geometry/look_at.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/geometry/se3.h"
#include "tests/support/random_poses.h"

namespace camstick {
namespace {

TEST(LookAt, TheTargetIsOnTheOpticalAxisAndTheImageDownIsWorldDown) {
  std::mt19937_64 rng(61);
  for (int i = 0; i < 1000; ++i) {
    const Pose eye = testing::random_pose(rng, 2.0);
    const Pose target = testing::random_pose(rng, 2.0);
    const Eigen::Vector3d p_W = eye.translation(), target_W = target.translation();
    // Views within 5 deg of vertical leave "down" ill-defined; the function excludes them.
    if (std::abs((target_W - p_W).normalized().z()) > std::cos(5.0 * M_PI / 180.0)) continue;
    const double roll = std::uniform_real_distribution<double>(-M_PI, M_PI)(rng);
    const Pose T_W_C = look_at(p_W, target_W, roll);
    EXPECT_TRUE(se3::is_valid(T_W_C, 1e-12));
    const Eigen::Vector3d target_C = T_W_C.inverse() * target_W;
    EXPECT_NEAR(target_C.x(), 0.0, 1e-12);
    EXPECT_NEAR(target_C.y(), 0.0, 1e-12);
    EXPECT_NEAR(target_C.z(), (target_W - p_W).norm(), 1e-12);
    // Without roll the image's y axis (down) has no horizontal-sideways part and points
    // downward; roll turns it about the optical axis by exactly `roll`.
    const Pose unrolled = look_at(p_W, target_W);
    EXPECT_LT(unrolled.linear().col(1).z(), 0.0);
    EXPECT_NEAR(unrolled.linear().col(0).z(), 0.0, 1e-12);
    const double angle = std::atan2(unrolled.linear().col(1).dot(T_W_C.linear().col(0)),
                                    unrolled.linear().col(0).dot(T_W_C.linear().col(0)));
    EXPECT_NEAR(angle, roll, 1e-9);
  }
}

}  // namespace
}  // namespace camstick
