// groundtruth_per_image.csv reads back to the doubles that were written (17 significant
// digits), invalid rows stay invalid, and a damaged file is named with its line.
#include "core/fusion/groundtruth_csv.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/errors.h"
#include "core/geometry/se3.h"

namespace camstick::fusion {
namespace {

using ::testing::HasSubstr;

TEST(GroundTruthCsv, RoundTripsExactly) {
  Vector6d xi;
  xi << 0.1234567890123, -2.5, 0.9, 0.3, -1.2, 2.9;
  CameraEstimate valid;
  valid.valid = true;
  valid.status = CameraEstimate::Status::kValid;
  valid.T_W_C = se3::exp(xi);
  Matrix6d A = Matrix6d::Random();
  valid.covariance = A * A.transpose() * 1e-7;
  CameraEstimate invalid;
  invalid.status = CameraEstimate::Status::kTimedOut;
  const std::vector<ImageStamp> images = {{1.25, "000000.png"}, {1.3, "000001.png"}};
  const std::string text = format_groundtruth_csv(images, {valid, invalid});
  const std::vector<GroundTruthRow> rows = parse_groundtruth_csv(text, "g.csv");
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].t_s, 1.25);
  EXPECT_EQ(rows[0].image, "000000.png");
  EXPECT_TRUE(rows[0].valid);
  EXPECT_EQ(rows[0].status, "valid");
  // The quaternion goes through 17 digits and a normalisation: within a few ulp.
  EXPECT_LE((rows[0].T_W_C.matrix() - valid.T_W_C.matrix()).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_EQ(rows[0].covariance, valid.covariance);
  EXPECT_FALSE(rows[1].valid);
  EXPECT_EQ(rows[1].status, "timed_out");
  // Another tool's copy: BOM and CRLF.
  std::string crlf = "\xEF\xBB\xBF";
  for (char c : text) crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
  EXPECT_EQ(parse_groundtruth_csv(crlf, "g.csv").size(), 2u);
}

TEST(GroundTruthCsv, DamageIsNamedWithFileAndLine) {
  const std::string text = format_groundtruth_csv({{1.0, "a.png"}}, {CameraEstimate{}});
  try {
    parse_groundtruth_csv("timestamp_s,image\n", "g.csv");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("g.csv:1: no column 'tx'"));
  }
  std::string bad = text;
  bad.replace(bad.rfind(",0,"), 3, ",1,");  // an invalid row marked valid: its nan values
  try {
    parse_groundtruth_csv(bad, "g.csv");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("g.csv:2: column tx is 'nan' (expected a finite number in a valid row)"));
  }
}

}  // namespace
}  // namespace camstick::fusion
