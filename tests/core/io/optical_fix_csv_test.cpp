// The tracker's optical-fix stream (core/io/optical_fix_csv.h), its place in the dataset
// directory, and which stream the fusion takes from it (core/fusion/dataset_fusion.h).
#include "core/io/optical_fix_csv.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/errors.h"
#include "core/fusion/dataset_fusion.h"
#include "core/geometry/se3.h"
#include "core/io/atomic_file.h"
#include "core/io/dataset_io.h"
#include "tests/support/temp_dir.h"

namespace camstick {
namespace {

using ::testing::HasSubstr;

std::string error_of(const std::string& text) {
  try {
    io::parse_optical_fix_csv(text, 1, "optical_1.csv");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

/// A full, correlated covariance (m^2, m rad, rad^2), positive definite.
Matrix6d covariance_example(double scale) {
  Matrix6d A = Matrix6d::Identity();
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) A(i, j) += 0.1 * (i + 1) * (j % 3 - 1);
  }
  return scale * A * A.transpose();
}

PoseSample fix_at(double t_s, int device, double scale) {
  const Vector6d xi = (Vector6d() << 0.5, -0.2, 1.3, 0.3, -0.1, 2.0).finished() * scale;
  return {t_s, device, se3::exp(xi), covariance_example(1e-7 * scale), true};
}

std::string header() {
  std::string h = "t_s,x_m,y_m,z_m,qx,qy,qz,qw";
  for (int i = 0; i < 6; ++i) {
    for (int j = i; j < 6; ++j) h += ",c" + std::to_string(i) + std::to_string(j);
  }
  return h + "\n";
}

/// One line with pose (t, identity) and the covariance's upper triangle `upper` (21 values).
std::string line(double t_s, const std::string& upper) {
  return std::to_string(t_s) + ",0,0,0,0,0,0,1," + upper + "\n";
}

std::string diagonal_upper(double d) {
  std::string s;
  for (int i = 0; i < 6; ++i) {
    for (int j = i; j < 6; ++j) s += (s.empty() ? "" : ",") + std::string(i == j ? std::to_string(d) : "0");
  }
  return s;
}

TEST(OpticalFixCsv, RoundTripIsExactToSeventeenDigits) {
  const std::vector<PoseSample> fixes = {fix_at(0.0166, 2, 1.0), fix_at(0.05, 2, 0.5)};
  const std::vector<PoseSample> back = io::parse_optical_fix_csv(io::format_optical_fix_csv(fixes, "test"), 2, "f");
  ASSERT_EQ(back.size(), 2u);
  for (size_t k = 0; k < 2; ++k) {
    EXPECT_EQ(back[k].device, 2);
    EXPECT_NEAR(back[k].t_s, fixes[k].t_s, 1e-12);
    EXPECT_LT(se3::log(back[k].T_W_H.inverse() * fixes[k].T_W_H).norm(), 1e-14);
    ASSERT_TRUE(back[k].covariance);
    EXPECT_EQ(*back[k].covariance, *fixes[k].covariance);  // 17 significant digits: the same doubles
  }
}

TEST(OpticalFixCsv, ReadsBomCrlfPlusSignsAndComments) {
  std::string h = header();
  h.pop_back();
  const std::string text =
      "\xEF\xBB\xBF# from elsewhere\r\n" + h + "\r\n+0.5, 1,2,3, 0,0,0,+1," + diagonal_upper(1e-6) + "\r\n";
  const std::vector<PoseSample> fixes = io::parse_optical_fix_csv(text, 1, "optical_1.csv");
  ASSERT_EQ(fixes.size(), 1u);
  EXPECT_EQ(fixes[0].t_s, 0.5);
  EXPECT_EQ(fixes[0].T_W_H.translation(), Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ((*fixes[0].covariance)(5, 5), 1e-6);
}

TEST(OpticalFixCsv, BadInputNamesFileLineAndWhatWasExpected) {
  EXPECT_THAT(error_of("t_s,x_m\n"), HasSubstr("optical_1.csv:1: header 't_s,x_m'"));
  EXPECT_THAT(error_of(""), HasSubstr("optical_1.csv:1: no header"));
  EXPECT_THAT(error_of(header() + "0.1,0,0,0,0,0,0,1\n"),
              HasSubstr("optical_1.csv:2: '0.1,0,0,0,0,0,0,1' (expected 29"));
  EXPECT_THAT(error_of(header() + "0.1,0,0,x,0,0,0,1," + diagonal_upper(1e-6) + "\n"),
              HasSubstr("optical_1.csv:2: field 4 'x' (expected a finite number)"));
  EXPECT_THAT(error_of(header() + "0.1,0,0,0,0,0,0,1.1," + diagonal_upper(1e-6) + "\n"),
              HasSubstr("optical_1.csv:2: quaternion norm 1.1"));
  EXPECT_THAT(error_of(header() + line(0.1, diagonal_upper(-1e-6))),
              HasSubstr("optical_1.csv:2: covariance c00..c55 (expected a symmetric positive-definite 6x6 matrix)"));
  EXPECT_THAT(error_of(header() + line(0.2, diagonal_upper(1e-6)) + line(0.2, diagonal_upper(1e-6))),
              HasSubstr("optical_1.csv:3: t_s 0.200000000 after 0.200000000 (expected strictly increasing)"));
}

Dataset two_controllers() {
  Dataset d;
  d.controller_1 = d.controller_2 = {{0.0, Pose::Identity()}};
  return d;
}

TEST(DatasetOpticalFixes, RoundTripThroughTheDatasetDirectoryAndMergeInTimeOrder) {
  testing::TempDir dir;
  Dataset d = two_controllers();
  d.optical_fixes[1] = {fix_at(0.02, 1, 1.0), fix_at(0.05, 1, 1.0)};
  d.optical_fixes[2] = {fix_at(0.02, 2, 2.0), fix_at(0.03, 2, 2.0)};
  io::write_dataset(d, dir.path(), "test");
  const Dataset back = io::load_dataset(dir.path());
  ASSERT_EQ(back.optical_fixes.size(), 2u);
  const std::vector<PoseSample> stream = back.optical_fix_stream();
  const std::vector<std::pair<double, int>> expected = {{0.02, 1}, {0.02, 2}, {0.03, 2}, {0.05, 1}};
  ASSERT_EQ(stream.size(), expected.size());
  for (size_t k = 0; k < stream.size(); ++k) {
    EXPECT_NEAR(stream[k].t_s, expected[k].first, 1e-12);
    EXPECT_EQ(stream[k].device, expected[k].second);
    EXPECT_TRUE(stream[k].covariance);
  }
}

TEST(DatasetOpticalFixes, ADatasetWithoutThemLoadsAsBeforeAndAnUnknownStreamIsAnError) {
  testing::TempDir dir;
  io::write_dataset(two_controllers(), dir.path(), "test");
  EXPECT_TRUE(io::load_dataset(dir.path()).optical_fixes.empty());
  io::write_file_atomically(dir.path() / "tracking/optical_0.csv", header());
  try {
    io::load_dataset(dir.path());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(),
                HasSubstr("optical_0.csv: unknown optical-fix stream (expected optical_1.csv or optical_2.csv)"));
  }
}

TEST(DatasetOpticalFixes, OnlyTheImuAidedFiltersTakeThemAtTheirOwnCovariance) {
  Dataset d = two_controllers();
  fusion::FusionOptions options;
  options.controller_noise.sample_covariance_scale = 20.0;
  // Without fixes every filter fuses the controllers' poses.
  EXPECT_FALSE(fusion::fusion_input(d, "imu-eskf", options).optical_fixes);
  d.optical_fixes[1] = {fix_at(0.02, 1, 1.0)};
  d.optical_fixes[2] = {fix_at(0.02, 2, 1.0)};
  const fusion::FusionInput pose_only = fusion::fusion_input(d, "eskf", options);
  EXPECT_FALSE(pose_only.optical_fixes);
  EXPECT_EQ(pose_only.stream.size(), 2u);
  EXPECT_FALSE(pose_only.stream[0].covariance);
  EXPECT_EQ(pose_only.options.controller_noise.sample_covariance_scale, 20.0);
  for (const char* filter : {"imu-eskf", "imu-eskf-gm"}) {
    const fusion::FusionInput with_imu = fusion::fusion_input(d, filter, options);
    EXPECT_TRUE(with_imu.optical_fixes) << filter;
    ASSERT_EQ(with_imu.stream.size(), 2u);
    EXPECT_EQ(*with_imu.stream[1].covariance, *d.optical_fixes[2][0].covariance);
    EXPECT_EQ(with_imu.options.controller_noise.sample_covariance_scale, 1.0);
    EXPECT_STREQ(with_imu.source(), "optical fixes");
  }
  // One controller's fixes alone: the other's poses would still hold its IMU.
  d.optical_fixes.erase(2);
  try {
    fusion::fusion_input(d, "imu-eskf", options);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("optical_2.csv: missing (expected the optical fixes of both controllers"));
  }
}

}  // namespace
}  // namespace camstick
