// Files written by other tools load: images.csv in camstick's, plain and EuRoC's
// header, a UTF-8 BOM, CRLF line ends, "+1.5", and TUM quaternions written to 4-6
// decimals (normalised within kTumQuaternionNormTolerance, refused beyond it).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/errors.h"
#include "core/geometry/se3.h"
#include "core/io/dataset_io.h"
#include "core/io/text_input.h"
#include "core/io/tum.h"

namespace camstick::io {
namespace {

using ::testing::HasSubstr;

const std::string kBom = "\xEF\xBB\xBF";

TEST(ImagesCsvConventions, AcceptsTheThreeHeaders) {
  for (const std::string header : {"timestamp_s,file", "timestamp,file"}) {
    const auto images = parse_images_csv(header + "\n0.5,a.png\n+1.5,b.png\n", "images.csv");
    ASSERT_EQ(images.size(), 2u) << header;
    EXPECT_EQ(images[1].t_s, 1.5);
    EXPECT_EQ(images[1].file, "b.png");
  }
  // EuRoC: integer nanoseconds, here with a BOM and CRLF as a Windows tool writes them.
  const auto euroc = parse_images_csv(kBom +
                                          "#timestamp [ns],filename\r\n1403636579763555584,1403636579763555584.png\r\n"
                                          "1403636579813555456,1403636579813555456.png\r\n",
                                      "data.csv");
  ASSERT_EQ(euroc.size(), 2u);
  EXPECT_EQ(euroc[0].file, "1403636579763555584.png");
  // Stamps near 1.4e9 s keep double's precision there (2.4e-7 s); their difference is exact to it.
  EXPECT_NEAR(euroc[1].t_s - euroc[0].t_s, 0.049999872, 5e-7);
  EXPECT_THAT([] { parse_images_csv("#timestamp [ns],filename\n1.5,a.png\n", "data.csv"); },
              ::testing::ThrowsMessage<InputError>(HasSubstr("data.csv:2: timestamp '1.5' (expected a non-negative "
                                                             "integer of nanoseconds)")));
  EXPECT_THAT([] { parse_images_csv("time,file\n", "images.csv"); },
              ::testing::ThrowsMessage<InputError>(HasSubstr("images.csv:1: header 'time,file'")));
}

TEST(ImagesCsvConventions, NanosecondsToSecondsIsTheNearestDouble) {
  // fraction / 1e9 is one correctly rounded division: the same double as parsing the decimal.
  EXPECT_EQ(seconds_from_ns(66666667), 0.066666667);
  EXPECT_DOUBLE_EQ(seconds_from_ns(3123456789), 3.123456789);  // two roundings: within 4 ulp
  EXPECT_EQ(ns_from_seconds(seconds_from_ns(123456789012)), 123456789012);
}

TEST(TumConventions, BomCrlfAndPlusSigns) {
  const Trajectory t = parse_tum(kBom + "# t tx ty tz qx qy qz qw\r\n+0.5 +1.5 -2 3e-1 0 0 0 +1\r\n", "a.tum");
  ASSERT_EQ(t.size(), 1u);
  EXPECT_EQ(t[0].t_s, 0.5);
  EXPECT_EQ(t[0].pose.translation().x(), 1.5);
  EXPECT_EQ(t[0].pose.translation().z(), 0.3);
}

TEST(TumConventions, QuaternionsOfFourDecimalsAreNormalised) {
  // A 30 deg rotation about z written to 4 decimals: norm 1 - 1.8e-5, within 1e-3.
  const Trajectory t = parse_tum("0 0 0 0 0 0 0.2588 0.9659\n", "a.tum");
  ASSERT_EQ(t.size(), 1u);
  const Eigen::Matrix3d R = t[0].pose.linear();
  EXPECT_NEAR((R.transpose() * R - Eigen::Matrix3d::Identity()).norm(), 0.0, 1e-15);  // a rotation
  EXPECT_NEAR(std::atan2(R(1, 0), R(0, 0)), M_PI / 6.0, 1e-4);                        // 4 decimals: angle to ~1e-4 rad
  EXPECT_THAT([] { parse_tum("0 0 0 0\n1 0 0 0 0 0 0 1.002\n", "b.tum"); },
              ::testing::ThrowsMessage<InputError>(HasSubstr("b.tum:1: 4 fields")));
  EXPECT_THAT([] { parse_tum("1 0 0 0 0 0 0 1.002\n", "b.tum"); },
              ::testing::ThrowsMessage<InputError>(HasSubstr("b.tum:1: quaternion norm 1.002 (expected 1 within "
                                                             "0.001)")));
}

}  // namespace
}  // namespace camstick::io
