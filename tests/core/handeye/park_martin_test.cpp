#include <gtest/gtest.h>

#include "tests/core/handeye/solver_test_support.h"

namespace camstick::handeye::testing {
namespace {

TEST(ParkMartin, RecoversTruthWithoutNoise) { expect_recovers_truth("park", 20.0); }

TEST(ParkMartin, RecoversTruthForRotationsPastNinetyDegrees) { expect_recovers_truth("park", 100.0); }

TEST(ParkMartin, AgreesWithOpenCvPark) { expect_agrees_with_opencv("park", OpenCvMethod::kPark); }

}  // namespace
}  // namespace camstick::handeye::testing
