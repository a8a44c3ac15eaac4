// vision/ of a dataset: one struct, written and read back through the same module, which
// the dataset reader uses too.
#include "core/io/vision_files.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/errors.h"
#include "core/geometry/se3.h"
#include "core/io/atomic_file.h"
#include "tests/support/temp_dir.h"

namespace camstick::io {
namespace {

using ::testing::HasSubstr;

VisionFiles example() {
  VisionFiles v;
  for (int k = 0; k < 3; ++k) {
    Vector6d xi;
    xi << 0.1 * k, -0.2, 0.3, 0.01 * k, 0.02, -0.03;
    v.target_in_camera.push_back({0.5 * k, se3::exp(xi)});
    Matrix6d C = Matrix6d::Identity() * (1e-6 * (k + 1));
    C(0, 1) = C(1, 0) = 1e-8;
    v.covariances.emplace_back(0.5 * k, C);
  }
  v.target_in_camera_header = "T_C_B from a test";
  DetectionCounts d;
  d.images = 5;
  d.detected = 3;
  d.skipped = {{"no_markers", 1}, {"too_few_markers", 1}};
  d.corner_rms_px_mean = 0.25;
  d.corner_rms_px_median = 0.2;
  d.corner_rms_px_max = 0.5;
  d.target_refined = true;
  d.refinement = DetectionCounts::Refinement{3, 0.4, 0.25};
  v.detection = d;
  v.refined_target_yaml = "dictionary: DICT_4X4_50\n";
  return v;
}

TEST(VisionFiles, WhatIsWrittenLoadsBack) {
  const testing::TempDir dir;
  const VisionFiles v = example();
  write_vision_files(v, dir.path());
  const VisionFiles back = load_vision_files(dir.path());
  ASSERT_EQ(back.target_in_camera.size(), 3u);
  for (size_t k = 0; k < 3; ++k) {
    EXPECT_NEAR(back.target_in_camera[k].t_s, v.target_in_camera[k].t_s, 1e-9);
    EXPECT_TRUE(back.target_in_camera[k].pose.isApprox(v.target_in_camera[k].pose, 1e-9));
    EXPECT_NEAR(back.covariances[k].first, v.covariances[k].first, 1e-9);
    EXPECT_TRUE(back.covariances[k].second.isApprox(v.covariances[k].second, 1e-8));
  }
  ASSERT_TRUE(back.detection.has_value());
  EXPECT_EQ(back.detection->images, 5);
  EXPECT_EQ(back.detection->skipped, v.detection->skipped);
  EXPECT_TRUE(back.detection->target_refined);
  ASSERT_TRUE(back.detection->refinement.has_value());
  EXPECT_EQ(back.detection->refinement->images_used, 3);
  EXPECT_EQ(back.refined_target_yaml, v.refined_target_yaml);
  for (const std::string& name : vision_file_names()) EXPECT_TRUE(std::filesystem::exists(dir.path() / name)) << name;
}

TEST(VisionFiles, OnlyThePartsGivenAreWritten) {
  const testing::TempDir dir;
  VisionFiles oracle;  // the simulator's oracle poses: no covariances, no counts
  oracle.target_in_camera = example().target_in_camera;
  write_vision_files(oracle, dir.path());
  EXPECT_TRUE(std::filesystem::exists(dir.path() / "target_in_camera.tum"));
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "target_in_camera_covariance.csv"));
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "detection.yaml"));
  const VisionFiles back = load_vision_files(dir.path());
  EXPECT_EQ(back.target_in_camera.size(), 3u);
  EXPECT_TRUE(back.covariances.empty());
  EXPECT_FALSE(back.detection.has_value());
}

TEST(VisionFiles, AMalformedCovarianceRowNamesFileAndLine) {
  std::string text = format_covariance_csv(example().covariances);
  text.replace(text.rfind(','), 1, ",x,");
  try {
    parse_covariance_csv(text, "cov.csv");
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("cov.csv:4:"));
  }
  EXPECT_THROW(parse_covariance_csv("t,c00\n", "cov.csv"), InputError);
}

}  // namespace
}  // namespace camstick::io
